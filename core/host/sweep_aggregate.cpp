#include "sweep_aggregate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <utility>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/csv_columns.hpp"
#include "mthrl/metrics/episode_log.hpp"
#include "mthrl/metrics/result_table.hpp"
#include "mthrl/metrics/statistics.hpp"
#include "mthrl/metrics/step_distributions.hpp"
#include "sweep_run.hpp"

namespace mthrl::host {
namespace {

struct MethodRuns {
  std::string method;
  std::vector<std::vector<metrics::EpisodeSummary>> per_seed;
  std::vector<std::string> seeds;
  std::vector<LateValidation> validation;  // of the runs that validated
  metrics::StepDistributions steps;        // the test steps of the runs that have them, pooled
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

// The checks that the methods drive rather than game the reward, from their test steps.
std::string driving_checks(const std::vector<MethodRuns>& methods) {
  std::string md =
      "| Method | test steps | below 5 m/s | abs(heading) p99 [deg] | abs(heading) max [deg] |\n"
      "|:---|---:|---:|---:|---:|\n";
  bool any = false;
  for (const MethodRuns& m : methods) {
    if (m.steps.steps() == 0) continue;
    any = true;
    md += fmt::format("| {} | {} | {:.2f}% | {:.0f} | {:.0f} |\n", m.method, m.steps.steps(),
                      m.steps.percent_slower_than(5), m.steps.abs_heading_quantile_deg(0.99),
                      m.steps.max_abs_heading_deg());
  }
  return any ? md : "";
}

// The table of the runs' late validation, in Markdown and CSV; none when no run validated.
std::optional<std::pair<std::string, std::string>> validation_tables(
    const std::vector<MethodRuns>& methods) {
  const bool any_validated = std::any_of(methods.begin(), methods.end(),
                                         [](const MethodRuns& m) { return !m.validation.empty(); });
  if (!any_validated) return std::nullopt;
  std::string md = fmt::format(
      "| Method | runs | TR, last {0} | CR_episode, last {0} | TR, last | last at episode | TR, "
      "best |\n"
      "|:---|---:|---:|---:|---:|---:|---:|\n",
      kLateValidations);
  std::string csv = "method,runs,TR_late,CR_episode_late,TR_last,last_episode,TR_best\n";
  for (const MethodRuns& m : methods) {
    if (m.validation.empty()) continue;
    LateValidation mean;
    for (const LateValidation& v : m.validation) {
      mean.tr += v.tr;
      mean.cr_episode += v.cr_episode;
      mean.last_tr += v.last_tr;
      mean.last_episode = std::max(mean.last_episode, v.last_episode);
      mean.best_tr += v.best_tr;
    }
    const auto n = static_cast<double>(m.validation.size());
    md += fmt::format("| {} | {} | {:.2f} | {:.1f}% | {:.2f} | {} | {:.2f} |\n", m.method,
                      m.validation.size(), mean.tr / n, 100 * mean.cr_episode / n, mean.last_tr / n,
                      mean.last_episode, mean.best_tr / n);
    csv += fmt::format("{},{},{},{},{},{},{}\n", m.method, m.validation.size(), mean.tr / n,
                       mean.cr_episode / n, mean.last_tr / n, mean.last_episode, mean.best_tr / n);
  }
  return std::pair{md, csv};
}

}  // namespace

std::optional<LateValidation> late_validation(const std::filesystem::path& eval_csv) {
  if (!std::filesystem::exists(eval_csv)) return std::nullopt;
  const io::CsvColumns c = io::read_csv_columns(eval_csv, {"episode", "TR", "CR_episode"});
  if (c.rows() == 0) return std::nullopt;
  const std::size_t from = c.rows() > kLateValidations ? c.rows() - kLateValidations : 0;
  LateValidation v;
  for (std::size_t r = from; r < c.rows(); ++r) {
    v.tr += c.at("TR")[r];
    v.cr_episode += c.at("CR_episode")[r];
  }
  const auto n = static_cast<double>(c.rows() - from);
  v.tr /= n;
  v.cr_episode /= n;
  v.last_tr = c.at("TR").back();
  v.last_episode = static_cast<std::int64_t>(c.at("episode").back());
  v.best_tr = *std::max_element(c.at("TR").begin(), c.at("TR").end());
  return v;
}

namespace {

// The complete runs' results of one of the tests (SweepPlan::results_dir).
struct Collected {
  std::vector<MethodRuns> methods;
  std::set<std::string> builds;
  std::vector<std::string> missing;  // "- <id>: why"
};

Collected collect(const SweepPlan& plan, const TestKind& kind) {
  Collected c;
  for (const PlannedRun& run : plan.runs) {
    const std::filesystem::path tested = plan.results_dir(run, kind);
    if (!plan.complete(run)) {
      const std::string line = last_log_line(plan.log_file(run));
      c.missing.push_back(fmt::format("- {}: {}", run.id, line.empty() ? "not run" : line));
      continue;
    }
    if (!std::filesystem::exists(tested / "episodes.csv")) {
      c.missing.push_back(
          fmt::format("- {}: no {}/ (the test was added after the run, and its "
                      "model is not here to run it)",
                      run.id, tested.filename().string()));
      continue;
    }
    auto it = std::find_if(c.methods.begin(), c.methods.end(),
                           [&](const MethodRuns& m) { return m.method == run.spec.method; });
    if (it == c.methods.end())
      it = c.methods.insert(c.methods.end(), MethodRuns{.method = run.spec.method,
                                                        .per_seed = {},
                                                        .seeds = {},
                                                        .validation = {},
                                                        .steps = {}});
    it->per_seed.push_back(metrics::EpisodeLog::read_csv(tested / "episodes.csv").summaries());
    it->seeds.push_back(std::to_string(run.spec.seed));
    if (const auto v = late_validation(plan.run_dir(run) / "eval.csv"))
      it->validation.push_back(*v);
    if (std::filesystem::exists(tested / "distributions.csv"))
      it->steps.merge(metrics::StepDistributions::read_csv(tested / "distributions.csv"));
    c.builds.insert(run_build(plan, run));
  }
  return c;
}

// The two tables (pooled over the test episodes of all seeds; the per-seed means) in Markdown
// under `title`, with the runs they cover; and as CSV.
std::pair<std::string, std::string> result_tables(const SweepPlan& plan, const Collected& c,
                                                  const std::string& title) {
  metrics::ResultTable pooled;
  metrics::ResultTable seed_means;
  std::vector<std::string> counts;
  for (const MethodRuns& m : c.methods) {
    const metrics::PooledSummary summary = metrics::pool_seeds(m.per_seed);
    pooled.add(m.method, summary.pooled);
    seed_means.add(m.method, summary.seed_means);
    counts.push_back(fmt::format("{} (seed{} {}: {} test episodes)", m.method,
                                 m.seeds.size() > 1 ? "s" : "", fmt::join(m.seeds, ", "),
                                 summary.pooled.count()));
  }
  std::string md = fmt::format(
      "# Sweep results\n\n{}: mean(std) over the pooled test episodes of all seeds.\n\n{}\n"
      "Seed spread: the mean of the per-seed means (their std over seeds).\n\n{}\n"
      "Runs: {} of {} complete: {}.\n\nBuilds: {}{}\n",
      title, pooled.markdown(), seed_means.markdown(), plan.runs.size() - c.missing.size(),
      plan.runs.size(), fmt::join(counts, "; "), fmt::join(c.builds, ", "),
      c.builds.size() > 1 ? " (the results mix builds)" : "");
  std::string csv =
      tagged_csv(pooled.csv(), "pooled", true) + tagged_csv(seed_means.csv(), "seed_means", false);
  return {md, csv};
}

std::string missing_runs(const Collected& c) {
  return c.missing.empty() ? "" : fmt::format("\nMissing runs:\n{}\n", fmt::join(c.missing, "\n"));
}

// What the tables of a test other than the final model's on its own env are of.
std::string test_title(const TestKind& kind) {
  const std::string best = kind.best ? "the best-validated models" : "";
  if (kind.env == nullptr) return fmt::format("Table II, {} (`mthrl eval RUN --model best`)", best);
  return fmt::format("On the {} env{}{} (`mthrl eval RUN{} --env {}`, no retraining)",
                     kind.env->env, kind.best ? ", " : "", best, kind.best ? " --model best" : "",
                     kind.env->env);
}

// aggregate-<kind>.{md,csv} of a test other than the final model's on its own env:
// aggregate-<env>, aggregate-best, aggregate-best-<env>.
void aggregate_test(const SweepPlan& plan, const TestKind& kind) {
  const Collected c = collect(plan, kind);
  if (c.methods.empty()) return;
  auto [md, csv] = result_tables(plan, c, test_title(kind));
  if (const std::string checks = driving_checks(c.methods); !checks.empty()) {
    md += "\nDriving, not gaming the reward (as in aggregate.md).\n\n" + checks;
  }
  md += missing_runs(c);
  const std::string name = "aggregate" + kind.dir().substr(std::string("test").size());
  write_file_atomically(plan.dir / (name + ".md"), md);
  write_file_atomically(plan.dir / (name + ".csv"), csv);
}

}  // namespace

AggregateReport aggregate_sweep(const SweepPlan& plan) {
  const Collected c = collect(plan, TestKind{});
  AggregateReport report{.markdown = {}, .missing = c.missing.size()};
  if (c.methods.empty()) return report;
  auto [md, csv] = result_tables(plan, c, "Table II");
  report.markdown = std::move(md);
  if (const std::string checks = driving_checks(c.methods); !checks.empty()) {
    report.markdown += fmt::format(
        "\nDriving, not gaming the reward (the test steps: the share below 5 m/s, and the heading "
        "relative to the lane, to 1 degree; 90 means 90 or more).\n\n{}",
        checks);
  }
  if (const auto validation = validation_tables(c.methods)) {
    const auto& [validation_md, validation_csv] = *validation;
    report.markdown += fmt::format(
        "\nValidation during training (eval.csv: greedy episodes on validation seeds, disjoint "
        "from the test seeds; the mean over the method's runs). What tuning picks by.\n\n{}",
        validation_md);
    write_file_atomically(plan.dir / "validation.csv", validation_csv);
  }
  report.markdown += missing_runs(c);
  write_file_atomically(plan.dir / "aggregate.md", report.markdown);
  write_file_atomically(plan.dir / "aggregate.csv", csv);
  for (const TestKind& kind : plan.tests()) {
    if (kind.best || kind.env != nullptr) aggregate_test(plan, kind);
  }
  return report;
}

}  // namespace mthrl::host
