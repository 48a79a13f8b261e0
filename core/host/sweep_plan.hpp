#pragma once
// The runs of a sweep, each checked and named by what it will compute.
//
// A run's identity is "<method>-s<seed>-<hash>", where hash is 16 hex digits of the FNV-1a of
// its resolved config (every key, defaults included: config.yaml of `mthrl train`) and of its
// test protocol. It names the run's directory, so a run whose config changed gets a directory of
// its own and is never mixed with the old results; a run that did not change finds its finished
// directory and is skipped.
//
//   <sweep dir>/runs/<id>/          a complete run: `mthrl train` + `mthrl eval` (+ the env tests'
//                                   test-<env>/) + sweep-run.yaml
//   <sweep dir>/runs/<id>.partial/  a run under way (or killed, or failed); renamed when complete
//   <sweep dir>/logs/<id>.log       the stdout and stderr of its `mthrl train` and `mthrl eval`

#include <filesystem>
#include <string>
#include <vector>

#include "mthrl/registry.hpp"
#include "sweep_file.hpp"

namespace mthrl::host {

struct PlannedRun {
  SweepRunSpec spec;
  std::string id;
  std::vector<std::string> train_overrides;  // spec.overrides, then runner.seed=<seed>
};

struct SweepPlan {
  std::filesystem::path dir;
  SweepEvalSpec eval;
  std::vector<PlannedRun> runs;

  std::filesystem::path run_dir(const PlannedRun& run) const { return dir / "runs" / run.id; }
  std::filesystem::path partial_dir(const PlannedRun& run) const {
    return dir / "runs" / (run.id + ".partial");
  }
  std::filesystem::path log_file(const PlannedRun& run) const {
    return dir / "logs" / (run.id + ".log");
  }
  // The stamp written last into a complete run's directory: its identity and the build.
  std::filesystem::path stamp(const PlannedRun& run) const {
    return run_dir(run) / "sweep-run.yaml";
  }
  bool complete(const PlannedRun& run) const { return std::filesystem::exists(stamp(run)); }
  // Where `mthrl eval --env <env>` of a complete run writes.
  std::filesystem::path env_test_dir(const PlannedRun& run, const std::string& env) const {
    return run_dir(run) / ("test-" + env);
  }
};

// Checks every run as `mthrl train` and `mthrl eval` would (config, plugins, their combination,
// the test overrides) and names it. Throws ConfigError, PluginError or std::invalid_argument (two
// runs with one identity) before anything is run or written.
SweepPlan plan_sweep(const Registry& registry, const SweepSpec& spec,
                     const std::filesystem::path& dir);

}  // namespace mthrl::host
