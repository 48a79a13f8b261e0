#pragma once
// The sweep's Table II, from the test episodes of its complete runs:
//
//   <sweep dir>/aggregate.md   the table of mean(std) over the pooled test episodes of all seeds
//                              (what the paper reports), the table of the per-seed means (their
//                              mean, and their std over seeds: the seed spread), the runs that
//                              are missing, with their error, and the builds the results mix
//   <sweep dir>/aggregate.csv  both tables: "stat,method,TR,..." with stat "pooled" or
//                              "seed_means", the columns of table.csv (metrics/result_table.hpp)
//
// A row per method in sweep order, over the runs of that method that are complete. Nothing in
// either file depends on timing or on how the runs were spread over workers.

#include <cstddef>
#include <string>
#include <vector>

#include "sweep_plan.hpp"

namespace mthrl::host {

struct AggregateReport {
  std::string markdown;  // aggregate.md
  std::size_t missing = 0;
};

// Writes aggregate.md and aggregate.csv atomically (nothing when no run is complete).
AggregateReport aggregate_sweep(const SweepPlan& plan);

}  // namespace mthrl::host
