#pragma once
// ResultTable: methods' results laid out like the paper's Table II, one row per method, written
// as table.md, table.csv and table.tex.
//
//   metrics::ResultTable table;
//   table.add("MTHRL-H", log.summaries());          // mean(std) over the episodes
//   table.add("RL-PTA", pooled.pooled);             // or any SummaryStats (a sweep's pool)
//   fmt::print("{}", table.markdown());
//   table.write(out_dir);                           // table.md, table.csv, table.tex, atomically
//
// Columns, in the paper's order (Table II prints TTC-T before TTC-C):
//   Method, TR, DS, TLC, AS, AA, CDD, CR_step, CR_episode, TTC_T, TTC_C
// A cell is mean(std) with the paper's decimals: AS 3, every other column 2, e.g. "15.32(1.20)".
// The two CR columns print the mean as a percentage and no std, as the paper does ("0.07%"); for
// CR_episode the std is sqrt(p (1 - p)) of the mean p anyway, and both are in SummaryStats and
// episodes.csv. TR_train, steps and time_s are not in the table.
//
// The three files hold the same cells:
//   table.md   a Markdown table with the units in the header ("DS [m/s]");
//   table.csv  header "method,TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_T,TTC_C", fields quoted
//              as RFC 4180 wants;
//   table.tex  a booktabs tabular with the paper's grouped header (Overall Perf., Efficiency,
//              Action Consistency, Safety); it needs \usepackage{booktabs,multirow}. Method names
//              are escaped for LaTeX, and '|' for Markdown.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/metrics/episode_summary.hpp"
#include "mthrl/metrics/statistics.hpp"

namespace mthrl::metrics {

struct ResultRow {
  std::string method;
  SummaryStats stats;
};

class MTHRL_API ResultTable {
 public:
  // Rows appear in the order added. Throws std::invalid_argument for an empty method name.
  void add(std::string method, const SummaryStats& stats);
  // summarize(episodes) as the row; throws std::invalid_argument for no episodes.
  void add(std::string method, std::span<const EpisodeSummary> episodes);

  std::span<const ResultRow> rows() const { return rows_; }

  std::string markdown() const;
  std::string csv() const;
  std::string latex() const;
  // Creates dir if needed and writes table.md, table.csv and table.tex into it, each atomically;
  // throws std::runtime_error naming the path that failed.
  void write(const std::filesystem::path& dir) const;

 private:
  std::vector<ResultRow> rows_;
};

}  // namespace mthrl::metrics
