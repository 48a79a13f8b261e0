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
//                                   test-<env>/, the best model's test-best[-<env>]/) +
//                                   sweep-run.yaml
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
  // Whether its policies learn: a rule (IDM + Stanley) has one model, so its test of the best
  // model is its test.
  bool learns = true;
};

// One of the tests of every run: of its final or its best-validated model, on its own env or on
// one of eval.envs.
struct TestKind {
  bool best = false;
  const SweepEnvTest* env = nullptr;  // null: the run's own env

  // "test", "test-best", "test-<env>", "test-best-<env>": its directory in a run's.
  std::string dir() const {
    return std::string(best ? "test-best" : "test") + (env != nullptr ? "-" + env->env : "");
  }
};

struct SweepPlan {
  std::filesystem::path dir;
  SweepEvalSpec eval;
  std::vector<PlannedRun> runs;
  // `mthrl sweep --retrain-missing-best`: complete runs that learn but have neither model-best/
  // nor its test (trained before mthrl kept one) are trained and tested again (sweep_run.hpp).
  bool retrain_missing_best = false;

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
  // Every test of the sweep, in the order they run: the final model's (own env, then
  // eval.envs), then with eval.best the best model's.
  std::vector<TestKind> tests() const {
    std::vector<TestKind> kinds;
    for (const bool best : {false, true}) {
      if (best && !eval.best) break;
      kinds.push_back({.best = best, .env = nullptr});
      for (const SweepEnvTest& env : eval.envs) kinds.push_back({.best = best, .env = &env});
    }
    return kinds;
  }
  // The tests `run` gets: tests(), without the best model's for a run that learns nothing.
  std::vector<TestKind> tests(const PlannedRun& run) const {
    std::vector<TestKind> kinds = tests();
    std::erase_if(kinds, [&](const TestKind& kind) { return kind.best && !run.learns; });
    return kinds;
  }
  // Where `kind`'s results of `run` are: for a run that learns nothing, its best model is its
  // final one.
  std::filesystem::path results_dir(const PlannedRun& run, TestKind kind) const {
    if (!run.learns) kind.best = false;
    return test_dir(run, kind);
  }
  // Where `mthrl eval [--model best] [--env <env>]` of a complete run writes.
  std::filesystem::path test_dir(const PlannedRun& run, const TestKind& kind) const {
    return run_dir(run) / kind.dir();
  }
};

// Checks every run as `mthrl train` and `mthrl eval` would (config, plugins, their combination,
// the test overrides) and names it. Throws ConfigError, PluginError or std::invalid_argument (two
// runs with one identity) before anything is run or written.
SweepPlan plan_sweep(const Registry& registry, const SweepSpec& spec,
                     const std::filesystem::path& dir);

}  // namespace mthrl::host
