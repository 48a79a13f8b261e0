#include "mthrl/metrics/episode_log.hpp"

#include "mthrl/io/atomic_file.hpp"
#include "text_format.hpp"

namespace mthrl::metrics {

std::string csv_columns() {
  std::string text;
  for (Metric m : kEpisodeColumns) {
    if (!text.empty()) text += ',';
    text += csv_name(m);
  }
  return text;
}

std::string csv_values(const EpisodeSummary& s) {
  std::string text;
  for (Metric m : kEpisodeColumns) {
    if (!text.empty()) text += ',';
    text += detail::exact(s.value(m));
  }
  return text;
}

namespace {

constexpr const char* kPer100sColumns = "TR_100s,TLC_100s,collisions_100s";

std::string per_100s_values(const EpisodeSummary& s) {
  return detail::exact(s.per_100s(s.tr)) + ',' + detail::exact(s.per_100s(s.tlc)) + ',' +
         detail::exact(s.per_100s(s.collisions()));
}

}  // namespace

void EpisodeLog::add(std::int64_t episode, std::uint64_t seed, const EpisodeSummary& summary) {
  rows_.push_back({.episode = episode, .seed = seed, .summary = summary});
}

std::vector<EpisodeSummary> EpisodeLog::summaries() const {
  std::vector<EpisodeSummary> out;
  out.reserve(rows_.size());
  for (const EpisodeRow& r : rows_) out.push_back(r.summary);
  return out;
}

std::string EpisodeLog::csv() const {
  std::string text = "episode,seed," + csv_columns() + ',' + kPer100sColumns + '\n';
  for (const EpisodeRow& r : rows_) {
    text += std::to_string(r.episode) + ',' + std::to_string(r.seed) + ',' + csv_values(r.summary) +
            ',' + per_100s_values(r.summary) + '\n';
  }
  return text;
}

void EpisodeLog::write_csv(const std::filesystem::path& path) const {
  write_file_atomically(path, csv());
}

}  // namespace mthrl::metrics
