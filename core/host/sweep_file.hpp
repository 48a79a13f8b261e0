#pragma once
// The sweep file of `mthrl sweep`, read strictly: an unknown key, a wrong type or a missing part
// is a ConfigError at its file:line:column, with a did-you-mean for misspelt keys.
//
//   configs: [../mthrl_h.yaml, ../ppo.yaml]  # the grid's methods (relative to this file)
//   seeds: [0, 1, 2, 3, 4]                   # runner.seed of the grid's runs
//   variants:                                # optional third grid axis: named --set groups
//     lr3e-4: [high.lr=3e-4]
//   order: seeds_first                       # optional: methods_first (the default)
//   runs:                                    # a list of runs instead of (or after) the grid
//     - {config: ../ppo.yaml, seed: 7, set: [low.lr=1e-4], name: ppo_lr}
//   set: [runner.episodes=100]               # --set of every run, before its own
//   eval: {episodes: 100, seed_base: 0, set: [env.duration=20]}   # the test of every run
//     record: 2                              # optional: its first 2 episodes as traces
//     best: true                             # optional: also test the best-validated models
//     envs:                                  # optional: further tests on other envs
//       highd: {episodes: 100, set: [env.path=data/highd]}   # `mthrl eval RUN --env highd`
//
// The grid is configs x variants x seeds, in that order (seeds innermost); `order: seeds_first`
// runs every method and variant at a seed before the next seed. A run's row in the
// aggregate is its config's stem ("mthrl_h"), "<stem>-<variant>" in a variant, or the list
// entry's `name`.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mthrl/config/source.hpp"

namespace mthrl::host {

struct SweepRunSpec {
  std::string method;  // the row of the aggregate
  std::filesystem::path config;
  std::uint64_t seed = 0;              // runner.seed
  std::vector<std::string> overrides;  // the sweep's `set`, then the variant's or the run's own
  std::vector<SourceLocation> override_wheres;  // where each override is written
  SourceLocation seed_where;
};

// A further test of every run on another env, `mthrl eval RUN --env <env>` (Table III: a
// policy trained on highway, tested on highD replay) into RUN/test-<env>; its own table is
// <sweep dir>/aggregate-<env>.{md,csv}.
struct SweepEnvTest {
  std::string env;  // the env plugin
  int episodes = 100;
  std::vector<std::string> overrides;
  std::vector<SourceLocation> override_wheres;
  SourceLocation where;  // of its key
};

// What `mthrl eval` of every run is given. `record`, `envs` and `best` add outputs, not results:
// they are not part of a run's identity, and a complete run that lacks one of them gets it
// (while its model is there).
struct SweepEvalSpec {
  int episodes = 100;
  std::uint64_t seed_base = 0;
  std::vector<std::string> overrides;
  std::vector<SourceLocation> override_wheres;
  int record = 0;  // the first `record` test episodes as traces (mthrl eval --record)
  std::vector<SweepEnvTest> envs;
  // Every test (and env test) once more with the run's best-validated model (mthrl eval --model
  // best) into RUN/test-best (test-best-<env>), aggregated as aggregate-best(-<env>).{md,csv}.
  bool best = false;
  SourceLocation best_where;  // of its key
};

struct SweepSpec {
  std::vector<SweepRunSpec> runs;  // in sweep order: the grid, then the list
  SweepEvalSpec eval;
};

// Reads and checks `file` (an `include:` at its top is honoured as in experiment configs).
// Throws ConfigError.
SweepSpec read_sweep_file(const std::filesystem::path& file);

}  // namespace mthrl::host
