#pragma once
// One run of a sweep: `mthrl train` into its .partial directory, `mthrl eval` of it, the stamp
// (sweep-run.yaml: identity, method, seed, build), then one rename to its final directory. A run
// found complete is skipped; an unfinished one resumes its training from its newest checkpoint
// (`mthrl train --resume`, bit-identical to an uninterrupted run), or starts anew when its
// training had not set its directory up yet; its test is rerun.
//
// With SweepPlan::retrain_missing_best, a complete run that learns but lacks both model-best/
// and test-best/ (a clone has the test, not the weights) is run again the same way, beside it in
// its .partial directory (its log goes on after the old one's). Training is deterministic, so the
// new test/episodes.csv must equal the old byte for byte: then the new run replaces the old; else
// the run fails with the reason and both are kept.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep_plan.hpp"

namespace mthrl::host {

struct RunOutcome {
  // kStopped: stopped by SIGINT or SIGTERM, its training checkpointed; the next sweep resumes it.
  enum class Status { kDone, kSkipped, kFailed, kStopped };
  Status status = Status::kDone;
  std::string error;  // kFailed: the failing command's last line of output
  double wall_s = 0;
};

// Whether the run has anything left to do: it is not complete, or it is but lacks a test or the
// traces of eval.record (added to the sweep file later) and still has the model to run them, or
// it is to be retrained (SweepPlan::retrain_missing_best).
bool has_work(const SweepPlan& plan, const PlannedRun& run);

// `global_args` are the host options the children need (--plugin-dir ...). Never throws for a
// failure of the run itself: that is the outcome.
RunOutcome execute_run(const SweepPlan& plan, std::size_t index,
                       const std::vector<std::string>& global_args);

// The last non-empty line of a run's log (the one-line error of a failing `mthrl` verb), or "".
std::string last_log_line(const std::filesystem::path& log);

// The build (commit) recorded in a complete run's stamp.
std::string run_build(const SweepPlan& plan, const PlannedRun& run);

}  // namespace mthrl::host
