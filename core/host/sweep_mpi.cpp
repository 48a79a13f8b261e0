#include "sweep_mpi.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <charconv>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include "sweep_workers.hpp"

namespace mthrl::host {
namespace {

constexpr int kTagReport = 1;  // a worker to rank 0: ready for its first run, or a run's outcome
constexpr int kTagWork = 2;    // rank 0 to a worker: the index of its next run, or -1: stop

class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    // Only the main thread calls MPI; rank 0's other thread waits on child runs.
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
      throw std::runtime_error("MPI_Init_thread failed");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

struct Report {
  long long index = -1;  // -1: ready, no outcome
  RunOutcome outcome;
};

// "<index> <status> <wall_s> <error>": the error is the rest of the text.
std::string encode(const Report& r) {
  return fmt::format("{} {} {} {}", r.index, static_cast<int>(r.outcome.status), r.outcome.wall_s,
                     r.outcome.error);
}

Report decode(const std::string& text) {
  Report r;
  const char* p = text.data();
  const char* end = p + text.size();
  int status = 0;
  p = std::from_chars(p, end, r.index).ptr + 1;
  p = std::from_chars(p, end, status).ptr + 1;
  p = std::from_chars(p, end, r.outcome.wall_s).ptr + 1;
  r.outcome.status = static_cast<RunOutcome::Status>(status);
  if (p < end) r.outcome.error.assign(p, end);
  return r;
}

// Rank 0's main thread: answers every report with the next run, until each worker was told to
// stop. It polls, because a blocking MPI_Recv spins a core that a run needs.
void serve(RunQueue& queue, int workers) {
  while (workers > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagReport, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    int size = 0;
    MPI_Get_count(&status, MPI_CHAR, &size);
    std::string text(static_cast<std::size_t>(size), '\0');
    MPI_Recv(text.data(), size, MPI_CHAR, status.MPI_SOURCE, kTagReport, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    const Report report = decode(text);
    if (report.index >= 0) queue.finish(static_cast<std::size_t>(report.index), report.outcome);
    const std::optional<std::size_t> next = queue.next();
    long long work = next ? static_cast<long long>(*next) : -1;
    MPI_Send(&work, 1, MPI_LONG_LONG, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    if (!next) --workers;
  }
}

// A rank other than 0: asks for a run, runs it, reports it, and asks again.
void work_for_rank0(const SweepPlan& plan, const std::vector<std::string>& global_args) {
  std::string report = encode({});
  for (;;) {
    MPI_Send(report.data(), static_cast<int>(report.size()), MPI_CHAR, 0, kTagReport,
             MPI_COMM_WORLD);
    long long work = -1;
    MPI_Recv(&work, 1, MPI_LONG_LONG, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (work < 0) return;
    const auto index = static_cast<std::size_t>(work);
    report = encode({.index = work, .outcome = execute_run(plan, index, global_args)});
  }
}

}  // namespace

std::size_t run_mpi(const SweepPlan& plan, const std::vector<std::string>& global_args,
                    bool& aggregates) {
  const MpiSession mpi;
  aggregates = mpi.rank() == 0;
  if (!aggregates) {
    const StopWatcher watcher(nullptr);
    work_for_rank0(plan, global_args);
    return 0;
  }
  RunQueue queue(plan, mpi.size());
  {
    const StopWatcher watcher(&queue);
    std::jthread own([&] { work_on(queue, plan, global_args); });
    serve(queue, mpi.size() - 1);
  }
  return queue.close();
}

}  // namespace mthrl::host
