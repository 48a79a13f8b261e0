#pragma once
// EpisodeLog: one row per episode, written as episodes.csv by `mthrl eval`.
//
//   metrics::EpisodeLog log;
//   log.add(episode, seed, accumulator.finish());
//   log.write_csv(out_dir / "episodes.csv");   // atomically
//   metrics::summarize(log.summaries());        // mean(std) per column
//   metrics::EpisodeLog::read_csv(path);        // the log back, exactly (a sweep's aggregate)
//
// episodes.csv: a header line, then one line per episode in the order added:
//   episode,seed,<csv_columns()>,TR_100s,TLC_100s,collisions_100s
// where the last three are the sums over the episode (TR, TLC, collisions) per 100 s of its
// driving (EpisodeSummary::per_100s). Numbers are printed in their shortest form that reads back
// exactly ("0.1", "1000", "1e-05"), so that the same episodes give the same bytes.
//
// csv_columns() and csv_values() give the metric part of such a row for other logs (the runner's
// progress.csv).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/metrics/episode_summary.hpp"

namespace mthrl::metrics {

// "TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_C,TTC_T,TR_train,steps,time_s"
MTHRL_API std::string csv_columns();
// The values of s in the order of csv_columns(), comma-separated, without a line break.
MTHRL_API std::string csv_values(const EpisodeSummary& s);

struct EpisodeRow {
  std::int64_t episode = 0;
  std::uint64_t seed = 0;  // the env seed the episode was reset with
  EpisodeSummary summary;
};

class MTHRL_API EpisodeLog {
 public:
  void add(std::int64_t episode, std::uint64_t seed, const EpisodeSummary& summary);

  std::span<const EpisodeRow> rows() const { return rows_; }
  std::vector<EpisodeSummary> summaries() const;

  // The whole file, header included.
  std::string csv() const;
  // Writes csv() to path with write_file_atomically(); throws std::runtime_error naming the path.
  void write_csv(const std::filesystem::path& path) const;

  // The log that csv() printed as `text`, every number exactly as it was. Throws
  // std::runtime_error "<origin>:<line>: ..." for another header or a malformed row.
  static EpisodeLog parse_csv(std::string_view text, const std::string& origin);
  // parse_csv() of the file at path; throws std::runtime_error naming the path.
  static EpisodeLog read_csv(const std::filesystem::path& path);

 private:
  std::vector<EpisodeRow> rows_;
};

}  // namespace mthrl::metrics
