#include "sweep_aggregate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/metrics/episode_log.hpp"
#include "mthrl/metrics/result_table.hpp"
#include "mthrl/metrics/statistics.hpp"
#include "sweep_run.hpp"

namespace mthrl::host {
namespace {

struct MethodRuns {
  std::string method;
  std::vector<std::vector<metrics::EpisodeSummary>> per_seed;
  std::vector<std::string> seeds;
};

// Every line of `table` but the header prefixed with "<stat>,", the header with "stat,".
std::string tagged_csv(const std::string& table, const char* stat, bool header) {
  std::istringstream in(table);
  std::string out;
  bool first = true;
  for (std::string line; std::getline(in, line); first = false) {
    if (first && !header) continue;
    out += (first ? std::string("stat") : std::string(stat)) + "," + line + "\n";
  }
  return out;
}

}  // namespace

AggregateReport aggregate_sweep(const SweepPlan& plan) {
  std::vector<MethodRuns> methods;
  std::set<std::string> builds;
  std::vector<std::string> missing;
  for (const PlannedRun& run : plan.runs) {
    if (!plan.complete(run)) {
      const std::string line = last_log_line(plan.log_file(run));
      missing.push_back(fmt::format("- {}: {}", run.id, line.empty() ? "not run" : line));
      continue;
    }
    auto it = std::find_if(methods.begin(), methods.end(),
                           [&](const MethodRuns& m) { return m.method == run.spec.method; });
    if (it == methods.end())
      it = methods.insert(methods.end(),
                          MethodRuns{.method = run.spec.method, .per_seed = {}, .seeds = {}});
    it->per_seed.push_back(
        metrics::EpisodeLog::read_csv(plan.run_dir(run) / "test" / "episodes.csv").summaries());
    it->seeds.push_back(std::to_string(run.spec.seed));
    builds.insert(run_build(plan, run));
  }
  AggregateReport report{.markdown = {}, .missing = missing.size()};
  if (methods.empty()) return report;

  metrics::ResultTable pooled;
  metrics::ResultTable seed_means;
  std::vector<std::string> counts;
  for (const MethodRuns& m : methods) {
    const metrics::PooledSummary summary = metrics::pool_seeds(m.per_seed);
    pooled.add(m.method, summary.pooled);
    seed_means.add(m.method, summary.seed_means);
    counts.push_back(fmt::format("{} (seed{} {}: {} test episodes)", m.method,
                                 m.seeds.size() > 1 ? "s" : "", fmt::join(m.seeds, ", "),
                                 summary.pooled.count()));
  }
  report.markdown = fmt::format(
      "# Sweep results\n\nTable II: mean(std) over the pooled test episodes of all seeds.\n\n{}\n"
      "Seed spread: the mean of the per-seed means (their std over seeds).\n\n{}\n"
      "Runs: {} of {} complete: {}.\n\nBuilds: {}{}\n",
      pooled.markdown(), seed_means.markdown(), plan.runs.size() - missing.size(), plan.runs.size(),
      fmt::join(counts, "; "), fmt::join(builds, ", "),
      builds.size() > 1 ? " (the results mix builds)" : "");
  if (!missing.empty()) {
    report.markdown += fmt::format("\nMissing runs:\n{}\n", fmt::join(missing, "\n"));
  }
  write_file_atomically(plan.dir / "aggregate.md", report.markdown);
  write_file_atomically(
      plan.dir / "aggregate.csv",
      tagged_csv(pooled.csv(), "pooled", true) + tagged_csv(seed_means.csv(), "seed_means", false));
  return report;
}

}  // namespace mthrl::host
