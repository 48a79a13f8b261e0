#include "sweep_workers.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "child_process.hpp"
#include "stop_request.hpp"

namespace mthrl::host {
namespace {

std::deque<std::size_t> incomplete(const SweepPlan& plan) {
  std::deque<std::size_t> out;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (has_work(plan, plan.runs[i])) out.push_back(i);
  }
  return out;
}

}  // namespace

RunQueue::RunQueue(const SweepPlan& plan, int slots)
    : plan_(plan),
      pending_(incomplete(plan)),
      progress_(plan.runs.size(), plan.runs.size() - pending_.size(), slots) {}

std::optional<std::size_t> RunQueue::next() {
  const std::lock_guard lock(mutex_);
  if (pending_.empty() || stopping_) return std::nullopt;
  const std::size_t index = pending_.front();
  pending_.pop_front();
  progress_.started();
  return index;
}

void RunQueue::finish(std::size_t index, const RunOutcome& outcome) {
  const std::lock_guard lock(mutex_);
  if (outcome.status == RunOutcome::Status::kStopped) {
    progress_.stopped();
  } else if (outcome.status == RunOutcome::Status::kFailed) {
    ++failed_;
    const PlannedRun& run = plan_.runs.at(index);
    progress_.failed(run.id, outcome.error, plan_.log_file(run).string());
  } else {
    progress_.done(outcome.wall_s);
  }
}

void RunQueue::stop() {
  const std::lock_guard lock(mutex_);
  stopping_ = true;
}

StopWatcher::StopWatcher(RunQueue* queue)
    : thread_([queue](const std::stop_token& token) {
        while (!token.stop_requested()) {
          if (const int signal = stop_signal(); signal != 0) {
            if (queue != nullptr) queue->stop();
            signal_children(signal);
            return;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
      }) {}

std::size_t RunQueue::close() {
  const std::lock_guard lock(mutex_);
  progress_.close();
  return failed_;
}

void work_on(RunQueue& queue, const SweepPlan& plan, const std::vector<std::string>& global_args) {
  while (const std::optional<std::size_t> index = queue.next()) {
    queue.finish(*index, execute_run(plan, *index, global_args));
  }
}

std::size_t run_local(const SweepPlan& plan, int workers,
                      const std::vector<std::string>& global_args) {
  RunQueue queue(plan, workers);
  const StopWatcher watcher(&queue);
  std::vector<std::jthread> threads;
  for (int w = 0; w < workers; ++w) {
    threads.emplace_back([&] { work_on(queue, plan, global_args); });
  }
  threads.clear();  // joins
  return queue.close();
}

}  // namespace mthrl::host
