// Gradient updates per second of td3 (and its ddpg mode) and sac, one thread, at the sizes of
// docs/algorithms.md: TD3's 256-256 with batch 256 and MTHRL's low-level prototype 256-128 with
// batch 128, on the low-level state z = (s, G_u): 42 state values + 69 guidance values.
//
//   build/bench/continuous_learners_bench

#include <benchmark/benchmark.h>

#include <vector>

#include "mthrl/rl/rng.hpp"
#include "sac/sac_learner.hpp"
#include "td3/td3_learner.hpp"

namespace mthrl::bench {
namespace {

constexpr int kObservation = 42 + 69;

PolicySetup low_level_setup() {
  PolicySetup s;
  s.observation_size = kObservation;
  s.continuous = {{-0.5235987755982988, -3.0}, {0.5235987755982988, 3.0}};
  s.seed = 1;
  return s;
}

// Fills the replay with random transitions until training is due, then times update().
void time_updates(benchmark::State& state, Policy& policy, int warmup) {
  rl::Rng rng(2);
  std::vector<float> z(kObservation), z_next(kObservation);
  PolicyOutput a;
  a.continuous = {0.0, 0.0};
  auto observe_one = [&] {
    for (float& v : z_next) v = static_cast<float>(rng.uniform(-1.0, 1.0));
    a.continuous = {rng.uniform(-0.5, 0.5), rng.uniform(-3.0, 3.0)};
    policy.observe(Transition{z, a, rng.uniform(), z_next, false, false, 1});
    z.swap(z_next);
  };
  for (int i = 0; i < warmup; ++i) observe_one();
  std::int64_t updates = 0;
  for (auto _ : state) {
    observe_one();
    updates += policy.update().updates;
  }
  state.counters["updates/s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}

void td3(benchmark::State& state, bool ddpg, std::vector<int> hidden, int batch) {
  td3::Td3Options o;
  o.ddpg = ddpg;
  o.actor.widths = o.critic.widths = hidden;
  o.replay.batch_size = batch;
  o.replay.train.start = 1000;
  td3::Td3Learner learner(o);
  learner.setup(low_level_setup());
  time_updates(state, learner, 1000);
}

void sac(benchmark::State& state, std::vector<int> hidden, int batch) {
  sac::SacOptions o;
  o.actor.widths = o.critic.widths = hidden;
  o.replay.batch_size = batch;
  o.replay.train.start = 1000;
  sac::SacLearner learner(o);
  learner.setup(low_level_setup());
  time_updates(state, learner, 1000);
}

BENCHMARK_CAPTURE(td3, td3_256x256_b256, false, {256, 256}, 256)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(td3, td3_prototype_256x128_b128, false, {256, 128}, 128)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(td3, ddpg_256x256_b256, true, {256, 256}, 256)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sac, sac_256x256_b256, {256, 256}, 256)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mthrl::bench

BENCHMARK_MAIN();
