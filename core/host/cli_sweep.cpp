// `mthrl sweep SWEEP.yaml [--out DIR] [--workers N] [--retrain-missing-best]
// [--list | --index I | --aggregate]`: the runs
// of a sweep file (sweep_file.hpp), each `mthrl train` then `mthrl eval` into a run directory of
// its own under DIR (sweep_plan.hpp), then one Table II of them all (sweep_aggregate.hpp).
//
// Every run is checked before any starts. The runs go to `--workers` local processes, or, under
// `mpirun`, to the MPI ranks (sweep_mpi.hpp); for a Slurm array, `--list` prints the runs,
// `--index I` runs the I-th, and `--aggregate` writes the table. A run found complete is
// skipped, so a sweep that stopped is finished by running it again. SIGINT or SIGTERM stops a
// sweep politely (stop_request.hpp): no new runs, the signal passed on to the runs under way,
// which checkpoint; exit status 130 or 143, and no aggregate. `--retrain-missing-best` (with
// eval.best) trains again the complete runs that have neither model-best/ nor test-best/, each
// checked to reproduce its test (sweep_run.hpp).

#include <fmt/format.h>

#include <cstdlib>
#include <thread>

#include "stop_request.hpp"
#include "sweep_aggregate.hpp"
#include "sweep_file.hpp"
#include "sweep_plan.hpp"
#include "sweep_run.hpp"
#include "sweep_workers.hpp"
#include "verbs.hpp"
#ifdef MTHRL_WITH_MPI
#include "sweep_mpi.hpp"
#endif

namespace mthrl::host {
namespace {

struct SweepArgs {
  std::string file;
  std::string out;
  int workers = 0;
  bool list = false;
  std::int64_t index = -1;
  bool aggregate = false;
  bool retrain_missing_best = false;
};

// Open MPI's mpirun, or a PMIx/PMI launcher (srun), sets these in every rank.
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

// The host options a child `mthrl` needs to find the same plugins.
std::vector<std::string> global_args(const PluginSearch& search) {
  std::vector<std::string> args;
  for (const auto& dir : search.dirs) args.insert(args.end(), {"--plugin-dir", dir.string()});
  if (search.only_given_dirs) args.emplace_back("--no-default-plugins");
  return args;
}

int list_runs(const SweepPlan& plan) {
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& run = plan.runs[i];
    fmt::print("{}\t{}\t{}\n", i, run.id, plan.complete(run) ? "complete" : "pending");
  }
  return kExitOk;
}

int run_one(const SweepPlan& plan, std::int64_t index, const std::vector<std::string>& global) {
  if (index < 0 || static_cast<std::size_t>(index) >= plan.runs.size()) {
    throw std::invalid_argument(
        fmt::format("--index {}: the sweep has runs 0..{}", index, plan.runs.size() - 1));
  }
  const auto i = static_cast<std::size_t>(index);
  const StopWatcher watcher(nullptr);  // passes SIGINT or SIGTERM on to the run's `mthrl`
  const RunOutcome outcome = execute_run(plan, i, global);
  const PlannedRun& run = plan.runs[i];
  switch (outcome.status) {
    case RunOutcome::Status::kSkipped:
      fmt::print("{}: complete already\n", plan.run_dir(run).string());
      return kExitOk;
    case RunOutcome::Status::kDone:
      fmt::print("{}\n", plan.run_dir(run).string());
      return kExitOk;
    case RunOutcome::Status::kStopped:
      fmt::print(stderr, "mthrl: {} {}\n", run.id, outcome.error);
      return stop_signal() != 0 ? 128 + stop_signal() : kExitFailure;
    case RunOutcome::Status::kFailed:
      fmt::print(stderr, "mthrl: error: {} failed: {} (log: {})\n", run.id, outcome.error,
                 plan.log_file(run).string());
      return kExitFailure;
  }
  return kExitFailure;
}

// After SIGINT or SIGTERM: no aggregate, and how to go on.
int stopped(const SweepPlan& plan) {
  std::size_t complete = 0;
  for (const PlannedRun& run : plan.runs) complete += plan.complete(run) ? 1 : 0;
  fmt::print(stderr,
             "mthrl: sweep stopped by {}: {} of {} runs complete; the runs under way kept their "
             "checkpoints; run the same command again to go on\n",
             signal_name(stop_signal()), complete, plan.runs.size());
  return 128 + stop_signal();
}

int aggregate(const SweepPlan& plan, std::size_t failed) {
  const AggregateReport report = aggregate_sweep(plan);
  if (report.markdown.empty()) {
    fmt::print(stderr, "mthrl: error: no run of the sweep is complete\n");
    return kExitFailure;
  }
  fmt::print("{}\n-> {}\n", report.markdown, (plan.dir / "aggregate.md").string());
  if (failed > 0 || report.missing > 0) {
    fmt::print(stderr, "mthrl: error: {} of {} runs are missing from the aggregate\n",
               report.missing, plan.runs.size());
    return kExitFailure;
  }
  return kExitOk;
}

int sweep_verb(const HostContext& context, const SweepArgs& args) {
  if (static_cast<int>(args.list) + static_cast<int>(args.index >= 0) +
          static_cast<int>(args.aggregate) >
      1) {
    throw std::invalid_argument("--list, --index and --aggregate exclude each other");
  }
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path("sweeps") / std::filesystem::path(args.file).stem()
                       : std::filesystem::path(args.out);
  SweepPlan plan = plan_sweep(context.registry, read_sweep_file(args.file), out);
  plan.retrain_missing_best = args.retrain_missing_best;
  if (plan.retrain_missing_best && !plan.eval.best) {
    throw std::invalid_argument(
        "--retrain-missing-best: the sweep file tests no best-validated models (eval.best)");
  }
  const std::vector<std::string> global = global_args(context.search);
  if (args.list) return list_runs(plan);
  if (args.aggregate) return aggregate(plan, 0);
  install_stop_handlers();
  if (args.index >= 0) return run_one(plan, args.index, global);

  if (launched_by_mpi()) {
#ifdef MTHRL_WITH_MPI
    bool aggregates = false;
    const std::size_t failed = run_mpi(plan, global, aggregates);
    if (stop_signal() != 0) return stopped(plan);
    return aggregates ? aggregate(plan, failed) : kExitOk;
#else
    throw std::invalid_argument(
        "started by mpirun, but this mthrl is built without MPI (install libopenmpi-dev and "
        "configure again)");
#endif
  }
  const int workers = args.workers > 0
                          ? args.workers
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::size_t failed = run_local(plan, workers, global);
  return stop_signal() != 0 ? stopped(plan) : aggregate(plan, failed);
}

}  // namespace

Handler add_sweep_verb(CLI::App& app, HostContext& context) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* verb = app.add_subcommand(
      "sweep", "Train and test every run of a sweep file, then aggregate them into Table II");
  verb->add_option("SWEEP", args->file, "The sweep file (YAML)")->required();
  verb->add_option("--out", args->out, "The sweep directory (default sweeps/<sweep file's stem>)")
      ->type_name("DIR");
  verb->add_option("--workers", args->workers,
                   "Runs at once on this machine (default: the number of cores)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  verb->add_flag("--list", args->list, "Print the runs: index, identity, complete or pending");
  verb->add_option("--index", args->index, "Run only the I-th run (0-based; a Slurm array task)")
      ->type_name("I")
      ->check(CLI::NonNegativeNumber);
  verb->add_flag("--retrain-missing-best", args->retrain_missing_best,
                 "Train again the complete runs without model-best/ and test-best/ (trained "
                 "before mthrl kept them); each must reproduce its test, or both are kept");
  verb->add_flag("--aggregate", args->aggregate,
                 "Only aggregate the complete runs into DIR/aggregate.{md,csv}");
  return [&context, args] { return sweep_verb(context, *args); };
}

}  // namespace mthrl::host
