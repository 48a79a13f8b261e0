#include "sweep_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>

#include "build_commit.hpp"
#include "child_process.hpp"
#include "mthrl/config/composer.hpp"
#include "mthrl/io/atomic_file.hpp"

namespace mthrl::host {
namespace {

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

std::vector<std::string> eval_args(const SweepPlan& plan, const PlannedRun& run) {
  std::vector<std::string> args = {"eval",        plan.partial_dir(run).string(),
                                   "--episodes",  std::to_string(plan.eval.episodes),
                                   "--seed-base", std::to_string(plan.eval.seed_base)};
  for (const std::string& assignment : plan.eval.overrides) {
    args.insert(args.end(), {"--set", assignment});
  }
  return args;
}

void write_stamp(const SweepPlan& plan, const PlannedRun& run, double wall_s) {
  write_file_atomically(
      plan.partial_dir(run) / "sweep-run.yaml",
      fmt::format("# Written by `mthrl sweep` once the run was trained and tested; the run is\n"
                  "# complete only with this file.\nid: \"{}\"\nmethod: \"{}\"\nseed: {}\n"
                  "build: \"{}\"\nwall_s: {:.1f}\n",
                  run.id, run.spec.method, run.spec.seed, kBuildCommit, wall_s));
}

}  // namespace

RunOutcome execute_run(const SweepPlan& plan, std::size_t index,
                       const std::vector<std::string>& global_args) {
  const PlannedRun& run = plan.runs.at(index);
  if (plan.complete(run)) return {.status = RunOutcome::Status::kSkipped, .error = {}, .wall_s = 0};
  const auto start = std::chrono::steady_clock::now();
  try {
    if (!resumable(plan, run)) {
      std::filesystem::remove_all(plan.partial_dir(run));
      std::filesystem::create_directories(plan.log_file(run).parent_path());
      std::filesystem::remove(plan.log_file(run));
    }
    for (const auto& verb : {train_args(plan, run), eval_args(plan, run)}) {
      std::vector<std::string> args = global_args;
      args.insert(args.end(), verb.begin(), verb.end());
      const int status = run_self(args, plan.log_file(run));
      if (status != 0) {
        const std::string line = last_log_line(plan.log_file(run));
        return {.status = RunOutcome::Status::kFailed,
                .error = fmt::format("mthrl {} exited with {}{}{}", verb.front(), status,
                                     line.empty() ? "" : ": ", line),
                .wall_s = 0};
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
