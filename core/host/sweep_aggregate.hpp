#pragma once
// The sweep's Table II, from the test episodes of its complete runs:
//
//   <sweep dir>/aggregate.md   the table of mean(std) over the pooled test episodes of all seeds
//                              (what the paper reports), the table of the per-seed means (their
//                              mean, and their std over seeds: the seed spread), the runs that
//                              are missing, with their error, and the builds the results mix
//   <sweep dir>/aggregate.csv  both tables: "stat,method,TR,..." with stat "pooled" or
//                              "seed_means", the columns of table.csv (metrics/result_table.hpp)
//   (aggregate.md also tables the checks that the methods drive rather than game the reward:
//   from the runs' test/distributions.csv, the share of test steps below 5 m/s and the
//   heading's extremes relative to the lane)
//   <sweep dir>/aggregate-<env>.{md,csv}, aggregate-best.{md,csv}, aggregate-best-<env>.{md,csv}
//                              the same tables of the other tests: on eval.envs, and with
//                              eval.best of the best-validated models
//   <sweep dir>/validation.csv the runs' validation late in training (eval.csv, validation
//                              seeds only), what tuning picks by: per method, the mean over its
//                              runs of TR and CR_episode over the last kLateValidations
//                              validations, of the last validation's TR and of the highest
//                              validation TR (the best model's); also in aggregate.md
//
// A row per method in sweep order, over the runs of that method that are complete. Nothing in
// either file depends on timing or on how the runs were spread over workers.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep_plan.hpp"

namespace mthrl::host {

// The late validation of one run.
inline constexpr std::size_t kLateValidations = 3;
struct LateValidation {
  double tr = 0, cr_episode = 0;  // means over the last kLateValidations rows of eval.csv
  double last_tr = 0;
  std::int64_t last_episode = 0;
  double best_tr = 0;  // the highest row's: the validation whose policies model-best/ holds
};
// Nothing when the run has no eval.csv or no row in it.
std::optional<LateValidation> late_validation(const std::filesystem::path& eval_csv);

struct AggregateReport {
  std::string markdown;  // aggregate.md
  std::size_t missing = 0;
};

// Writes aggregate.md and aggregate.csv atomically (nothing when no run is complete).
AggregateReport aggregate_sweep(const SweepPlan& plan);

}  // namespace mthrl::host
