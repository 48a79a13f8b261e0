#pragma once
// Handing a sweep's runs to workers: a queue that gives the next run to whichever worker asks
// first, so that runs of uneven length balance, and records what became of each. The local
// backend is `workers` threads, each waiting on one child run at a time; the MPI backend
// (sweep_mpi.hpp) hands the same queue's runs to its ranks.

#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sweep_plan.hpp"
#include "sweep_progress.hpp"
#include "sweep_run.hpp"

namespace mthrl::host {

// Thread-safe.
class RunQueue {
 public:
  // The runs of `plan` not complete yet, in sweep order; `slots` run at once.
  RunQueue(const SweepPlan& plan, int slots);

  // The index of the next run to start, or nullopt when none is left or the sweep stops.
  std::optional<std::size_t> next();
  void finish(std::size_t index, const RunOutcome& outcome);
  // Starts no more runs.
  void stop();
  // The runs that failed so far; and ends the progress line.
  std::size_t close();

 private:
  std::mutex mutex_;
  const SweepPlan& plan_;
  std::deque<std::size_t> pending_;
  bool stopping_ = false;
  SweepProgress progress_;
  std::size_t failed_ = 0;
};

// While a sweep runs: once a stop is asked for (stop_request.hpp), `queue` (when given) starts no
// more runs and the runs under way get the signal, so that each checkpoints and stops.
class StopWatcher {
 public:
  explicit StopWatcher(RunQueue* queue);

 private:
  std::jthread thread_;  // polls every 50 ms; joined on destruction
};

// Runs the queue's runs one after another until it is empty.
void work_on(RunQueue& queue, const SweepPlan& plan, const std::vector<std::string>& global_args);

// The local backend: `workers` threads of work_on. Returns the number of failed runs.
std::size_t run_local(const SweepPlan& plan, int workers,
                      const std::vector<std::string>& global_args);

}  // namespace mthrl::host
