// Training throughput of MTHRL-H and MTHRL-HS (configs/mthrl_h.yaml, mthrl_hs.yaml: the prototype
// sizes) through the runner of Algorithm 1, in low-level steps per second with every update
// included, and where the time goes (RunnerProfile: env, guidance, acting of each level, updates
// of each level, the Eq. 15 rewrite inside the low level's updates, the safety module).
//
//   build/release/bench/runner_bench --benchmark_min_time=5 --benchmark_repetitions=3
//
// Warm-up first: both learners train from their train.start on (the low level's prototype 500
// transitions; the high level's 500 decisions are shortened to 50 so that the bench reaches the
// steady state of both in seconds). The paper's budget, 2M low-level steps in under 30 minutes
// per seed on one core, needs at least 1,100 steps/s.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/runner.hpp"

namespace {

using mthrl::runner::Runner;

std::unique_ptr<Runner> make_runner(mthrl::Registry& registry, const char* file,
                                    std::vector<std::string> overrides) {
  const std::filesystem::path config = std::filesystem::path(MTHRL_SOURCE_DIR) / "configs" / file;
  overrides.insert(overrides.end(), {"high.train.start=50", "runner.seed=1"});
  const mthrl::ExperimentConfig c =
      mthrl::validate_experiment(mthrl::compose_config(config, overrides), registry);
  return std::make_unique<Runner>(mthrl::runner::make_hierarchy(c, registry),
                                  mthrl::runner::read_runner_options(c.runner));
}

void train(benchmark::State& state, const char* config, std::vector<std::string> overrides) {
  mthrl::Registry registry(mthrl::Registry::Options{
      .plugin_dirs = {MTHRL_PLUGIN_DIR}, .use_environment = false, .use_default_dir = false});
  registry.discover();
  std::unique_ptr<Runner> runner = make_runner(registry, config, std::move(overrides));
  std::int64_t episode = 0, steps = 0;
  bool high_trained = false;
  while (steps < 2000 || !high_trained) {
    const auto r =
        runner->run_episode(Runner::training_seed(1, episode++), mthrl::ActMode::kExplore);
    steps += r.metrics.steps;
    for (const auto& [name, value] : r.losses)
      high_trained = high_trained || name == "high.updates";
  }
  runner->set_profiling(true);
  for (auto _ : state) {
    runner->run_episode(Runner::training_seed(1, episode++), mthrl::ActMode::kExplore);
  }
  const mthrl::runner::RunnerProfile& p = runner->profile();
  state.counters["steps"] = static_cast<double>(p.steps);
  state.counters["steps_per_s"] = static_cast<double>(p.steps) / p.total;
  state.counters["us_per_step"] = 1e6 * p.total / static_cast<double>(p.steps);
  for (const auto& [name, part] : {std::pair{"env", p.env},
                                   {"guidance", p.guidance},
                                   {"high_act", p.high_act},
                                   {"low_act", p.low_act},
                                   {"low_update", p.low_update},
                                   {"high_update", p.high_update},
                                   {"bootstrap", p.bootstrap},
                                   {"safety", p.safety}}) {
    state.counters[std::string("share_") + name] = part / p.total;
  }
}
BENCHMARK_CAPTURE(train, mthrl_h, "mthrl_h.yaml", std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond);
// eta at its final 0.9 from the start, so that the corrections act as they do late in training.
BENCHMARK_CAPTURE(train, mthrl_hs, "mthrl_hs.yaml",
                  std::vector<std::string>{"safety.eta.initial=0.9"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
