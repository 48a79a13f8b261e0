#include "sweep_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <optional>

#include "build_commit.hpp"
#include "child_process.hpp"
#include "mthrl/config/composer.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/read_file.hpp"
#include "stop_request.hpp"

namespace mthrl::host {
namespace {

RunOutcome stopped() {
  return {.status = RunOutcome::Status::kStopped,
          .error = "stopped; its checkpoint resumes it in the next sweep",
          .wall_s = 0};
}

// A partial directory that `mthrl train` had set up (run.yaml is written once its config is)
// resumes from its newest checkpoint; anything else starts anew.
bool resumable(const SweepPlan& plan, const PlannedRun& run) {
  return std::filesystem::is_regular_file(plan.partial_dir(run) / "run.yaml");
}

std::vector<std::string> train_args(const SweepPlan& plan, const PlannedRun& run) {
  if (resumable(plan, run)) return {"train", "--resume", plan.partial_dir(run).string()};
  std::vector<std::string> args = {"train", run.spec.config.string(), "--run-dir",
                                   plan.partial_dir(run).string()};
  for (const std::string& assignment : run.train_overrides) {
    args.insert(args.end(), {"--set", assignment});
  }
  return args;
}

// `mthrl eval DIR` of one test: its episodes, the sweep's test seeds, the model and env it names
// (the final model's test on the run's own env also records eval.record's traces), then its
// overrides.
std::vector<std::string> test_args(const SweepPlan& plan, const std::filesystem::path& dir,
                                   const TestKind& kind) {
  const int episodes = kind.env != nullptr ? kind.env->episodes : plan.eval.episodes;
  std::vector<std::string> args = {"eval",        dir.string(),
                                   "--episodes",  std::to_string(episodes),
                                   "--seed-base", std::to_string(plan.eval.seed_base)};
  if (kind.best) args.insert(args.end(), {"--model", "best"});
  if (kind.env != nullptr) {
    args.insert(args.end(), {"--env", kind.env->env});
  } else if (!kind.best && plan.eval.record > 0) {
    args.insert(args.end(), {"--record", std::to_string(plan.eval.record)});
  }
  const auto& overrides = kind.env != nullptr ? kind.env->overrides : plan.eval.overrides;
  for (const std::string& assignment : overrides) args.insert(args.end(), {"--set", assignment});
  return args;
}

// Runs `mthrl` with each of `verbs` in turn into the run's log, stopping at the first that fails
// or is stopped; nullopt when all succeed.
std::optional<RunOutcome> run_verbs(const SweepPlan& plan, const PlannedRun& run,
                                    const std::vector<std::vector<std::string>>& verbs,
                                    const std::vector<std::string>& global_args) {
  for (const auto& verb : verbs) {
    if (stop_signal() != 0) return stopped();
    std::vector<std::string> args = global_args;
    args.insert(args.end(), verb.begin(), verb.end());
    const int status = run_self(args, plan.log_file(run));
    if (status == 128 + SIGINT || status == 128 + SIGTERM) return stopped();
    if (status != 0) {
      const std::string line = last_log_line(plan.log_file(run));
      return RunOutcome{.status = RunOutcome::Status::kFailed,
                        .error = fmt::format("mthrl {} exited with {}{}{}", verb.front(), status,
                                             line.empty() ? "" : ": ", line),
                        .wall_s = 0};
    }
  }
  return std::nullopt;
}

// The tests that a complete run lacks (their episodes.csv), of those whose model it has.
std::vector<TestKind> missing_tests(const SweepPlan& plan, const PlannedRun& run) {
  std::vector<TestKind> missing;
  for (const TestKind& kind : plan.tests(run)) {
    const char* model = kind.best ? "model-best" : "model";
    if (!std::filesystem::exists(plan.test_dir(run, kind) / "episodes.csv") &&
        std::filesystem::exists(plan.run_dir(run) / model)) {
      missing.push_back(kind);
    }
  }
  return missing;
}

// Whether a complete run lacks the traces of eval.record (added to the sweep after it was run),
// and has the model to record them.
bool missing_traces(const SweepPlan& plan, const PlannedRun& run) {
  return plan.eval.record > 0 &&
         !std::filesystem::exists(plan.run_dir(run) / "test" / "traces" /
                                  fmt::format("episode_{}.json", plan.eval.record - 1)) &&
         std::filesystem::exists(plan.run_dir(run) / "model");
}

// A complete run that lacks an output added to the sweep after it was run (an env test, a test
// of the best model, the traces): the tests again, from its models. They are deterministic, so the
// test's files come out the same.
RunOutcome complete_outputs(const SweepPlan& plan, const PlannedRun& run,
                            const std::vector<std::string>& global_args) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<std::string>> verbs;
  if (missing_traces(plan, run)) verbs.push_back(test_args(plan, plan.run_dir(run), {}));
  for (const TestKind& kind : missing_tests(plan, run)) {
    verbs.push_back(test_args(plan, plan.run_dir(run), kind));
  }
  if (const auto failed = run_verbs(plan, run, verbs, global_args)) return *failed;
  return {
      .status = RunOutcome::Status::kDone,
      .error = {},
      .wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

void write_stamp(const SweepPlan& plan, const PlannedRun& run, double wall_s) {
  write_file_atomically(
      plan.partial_dir(run) / "sweep-run.yaml",
      fmt::format("# Written by `mthrl sweep` once the run was trained and tested; the run is\n"
                  "# complete only with this file.\nid: \"{}\"\nmethod: \"{}\"\nseed: {}\n"
                  "build: \"{}\"\nwall_s: {:.1f}\n",
                  run.id, run.spec.method, run.spec.seed, kBuildCommit, wall_s));
}

// Whether a complete run is to be trained again for its model-best/: it lacks the best model's
// test, and the model to run it.
bool retrains(const SweepPlan& plan, const PlannedRun& run) {
  return plan.retrain_missing_best && run.learns && plan.complete(run) &&
         !std::filesystem::exists(plan.run_dir(run) / "model-best") &&
         !std::filesystem::exists(plan.test_dir(run, {.best = true, .env = nullptr}) /
                                  "episodes.csv");
}

// "" when the retrained run's test reproduces the complete run's, else why not.
std::string reproduction_error(const SweepPlan& plan, const PlannedRun& run) {
  const std::filesystem::path old_test = plan.run_dir(run) / "test" / "episodes.csv";
  const std::filesystem::path new_test = plan.partial_dir(run) / "test" / "episodes.csv";
  constexpr std::size_t kLimit = std::size_t{1} << 30;  // a test table, far below it
  if (io::read_file_bounded(old_test, kLimit) == io::read_file_bounded(new_test, kLimit)) return "";
  return fmt::format(
      "retrained, its {} differs from the complete run's {} (build {} then, {} now): kept both",
      new_test.string(), old_test.string(), run_build(plan, run), kBuildCommit);
}

}  // namespace

bool has_work(const SweepPlan& plan, const PlannedRun& run) {
  if (!plan.complete(run) || retrains(plan, run)) return true;
  return missing_traces(plan, run) || !missing_tests(plan, run).empty();
}

RunOutcome execute_run(const SweepPlan& plan, std::size_t index,
                       const std::vector<std::string>& global_args) {
  const PlannedRun& run = plan.runs.at(index);
  const bool retraining = retrains(plan, run);
  if (plan.complete(run) && !retraining) {
    if (has_work(plan, run)) return complete_outputs(plan, run, global_args);
    return {.status = RunOutcome::Status::kSkipped, .error = {}, .wall_s = 0};
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    if (!resumable(plan, run)) {
      std::filesystem::remove_all(plan.partial_dir(run));
      std::filesystem::create_directories(plan.log_file(run).parent_path());
      if (!retraining) std::filesystem::remove(plan.log_file(run));
    }
    std::vector<std::vector<std::string>> verbs = {train_args(plan, run)};
    for (const TestKind& kind : plan.tests(run)) {
      verbs.push_back(test_args(plan, plan.partial_dir(run), kind));
    }
    if (const auto failed = run_verbs(plan, run, verbs, global_args)) return *failed;
    if (retraining) {
      if (std::string error = reproduction_error(plan, run); !error.empty()) {
        return {.status = RunOutcome::Status::kFailed, .error = std::move(error), .wall_s = 0};
      }
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_stamp(plan, run, wall_s);
    std::filesystem::remove_all(plan.run_dir(run));  // an unstamped leftover of a crash
    std::filesystem::rename(plan.partial_dir(run), plan.run_dir(run));
    return {.status = RunOutcome::Status::kDone, .error = {}, .wall_s = wall_s};
  } catch (const std::exception& e) {
    return {.status = RunOutcome::Status::kFailed, .error = e.what(), .wall_s = 0};
  }
}

std::string last_log_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string last;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) last = line;
  }
  return last;
}

std::string run_build(const SweepPlan& plan, const PlannedRun& run) {
  const ConfigNode stamp = load_config(plan.stamp(run));
  const ConfigNode* build = stamp.find("build");
  return build != nullptr && build->is_scalar() ? build->text() : "unknown";
}

}  // namespace mthrl::host
