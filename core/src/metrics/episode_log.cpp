#include "mthrl/metrics/episode_log.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "mthrl/io/atomic_file.hpp"
#include "text_format.hpp"

namespace mthrl::metrics {
namespace {

// The derived columns after the metrics: sums per 100 s of driving, recomputed from the metrics
// (and so not read back).
constexpr const char* kPer100sColumns = "TR_100s,TLC_100s,collisions_100s";
constexpr std::size_t kPer100sCount = 3;

std::string per_100s_values(const EpisodeSummary& s) {
  return detail::exact(s.per_100s(s.tr)) + ',' + detail::exact(s.per_100s(s.tlc)) + ',' +
         detail::exact(s.per_100s(s.collisions()));
}

std::string header() { return "episode,seed," + csv_columns() + ',' + kPer100sColumns; }

// Reads the whole of `field` into out; from_chars reads back exactly what fmt's "{}" wrote.
template <class T>
bool parse_field(std::string_view field, T& out) {
  const char* end = field.data() + field.size();
  const auto [stop, error] = std::from_chars(field.data(), end, out);
  return error == std::errc() && stop == end;
}

EpisodeRow parse_row(std::string_view line, const std::string& where) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const std::size_t expected = 2 + kEpisodeColumns.size() + kPer100sCount;
  if (fields.size() != expected) {
    throw std::runtime_error(
        fmt::format("{}: {} fields, expected {}", where, fields.size(), expected));
  }
  EpisodeRow row;
  bool ok = parse_field(fields[0], row.episode) && parse_field(fields[1], row.seed);
  for (std::size_t k = 0; ok && k < kEpisodeColumns.size(); ++k) {
    double v = 0;
    ok = parse_field(fields[2 + k], v);
    row.summary.set(kEpisodeColumns[k], v);
  }
  for (std::size_t k = expected - kPer100sCount; ok && k < expected; ++k) {
    double derived = 0;
    ok = parse_field(fields[k], derived);
  }
  if (!ok) throw std::runtime_error(fmt::format("{}: not a row of numbers", where));
  return row;
}

}  // namespace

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
  std::string text = header() + '\n';
  for (const EpisodeRow& r : rows_) {
    text += std::to_string(r.episode) + ',' + std::to_string(r.seed) + ',' + csv_values(r.summary) +
            ',' + per_100s_values(r.summary) + '\n';
  }
  return text;
}

void EpisodeLog::write_csv(const std::filesystem::path& path) const {
  write_file_atomically(path, csv());
}

EpisodeLog EpisodeLog::parse_csv(std::string_view text, const std::string& origin) {
  EpisodeLog log;
  int number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    const std::string where = fmt::format("{}:{}", origin, ++number);
    if (number == 1) {
      if (line != header()) throw std::runtime_error(where + ": not the header of episodes.csv");
      continue;
    }
    const EpisodeRow row = parse_row(line, where);
    log.add(row.episode, row.seed, row.summary);
  }
  if (number == 0) throw std::runtime_error(origin + ": empty, not an episodes.csv");
  return log;
}

EpisodeLog EpisodeLog::read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path.string()));
  std::stringstream text;
  text << in.rdbuf();
  return parse_csv(text.str(), path.string());
}

}  // namespace mthrl::metrics
