// Minibatch gradient steps per second of ppo, one thread, at the sizes of docs/algorithms.md:
// 256-256 leaky ReLU actor and critic, minibatch 512 (rollout 8192 / 16), on the low-level state
// z = (s, G_u) of 42 + 69 values with 2 actions (steer, accel).
//
//   build/bench/ppo_bench

#include <benchmark/benchmark.h>

#include "mthrl/rl/rng.hpp"
#include "ppo/ppo_learner.hpp"

namespace mthrl::bench {
namespace {

constexpr int kObservation = 42 + 69;
constexpr int kActions = 2;

// A minibatch of random rows: the values do not change the cost of a step.
rl::RolloutBatch random_batch(int rows) {
  rl::Rng rng(2);
  auto fill = [&](nn::Matrix& m, int cols, double low, double high) {
    m.resize(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) {
      m.data()[i] = static_cast<float>(rng.uniform(low, high));
    }
  };
  rl::RolloutBatch b;
  fill(b.observation, kObservation, -1, 1);
  fill(b.action, kActions, -1, 1);
  fill(b.log_prob, 1, -3, 0);
  fill(b.advantage, 1, -1, 1);
  fill(b.value_target, 1, -5, 5);
  return b;
}

void ppo_minibatch(benchmark::State& state, int rows) {
  ppo::PpoLearner learner{ppo::PpoOptions{}};
  PolicySetup s;
  s.observation_size = kObservation;
  s.continuous = {{-0.5235987755982988, -3.0}, {0.5235987755982988, 3.0}};
  s.seed = 1;
  learner.setup(s);
  const rl::RolloutBatch batch = random_batch(rows);
  for (auto _ : state) benchmark::DoNotOptimize(learner.train_minibatch(batch));
  state.counters["updates/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(ppo_minibatch, ppo_256x256_b512, 512)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mthrl::bench

BENCHMARK_MAIN();
