// Updates/s of the pac and dqn learners at the network sizes of docs/algorithms.md, one thread:
// each iteration observes one transition and takes the gradient step update() schedules for it
// (replay sampling, targets, critic + actor for pac, Adam, Polyak targets).
//
//   build-pac/bench/pac_dqn_bench

#include <benchmark/benchmark.h>

#include <vector>

#include "dqn/dqn_policy.hpp"
#include "pac/pac_policy.hpp"

namespace {

constexpr int kObservation = 42;  // high-level state of the highway scenarios
constexpr int kWarmup = 2000;

// Observes random one-step transitions into `policy` (whose action comes from act()).
class Feeder {
 public:
  explicit Feeder(std::uint64_t seed) : rng_(seed), s_(kObservation), next_(kObservation) {}

  void step(mthrl::Policy& policy) {
    for (float& v : s_) v = static_cast<float>(rng_.uniform(-1, 1));
    for (float& v : next_) v = static_cast<float>(rng_.uniform(-1, 1));
    policy.act(s_, mthrl::ActMode::kExplore, out_);
    mthrl::Transition t;
    t.observation = s_;
    t.action = out_;
    t.reward = rng_.uniform();
    t.next_observation = next_;
    t.terminated = rng_.bernoulli(0.05);
    t.steps = 10;  // a 1 s high-level step of ten 0.1 s low-level steps
    policy.observe(t);
  }

 private:
  mthrl::rl::Rng rng_;
  std::vector<float> s_, next_;
  mthrl::PolicyOutput out_;
};

void run(benchmark::State& state, mthrl::Policy& policy) {
  Feeder feeder(1);
  for (int i = 0; i < kWarmup; ++i) feeder.step(policy);
  std::int64_t updates = 0;
  for (auto _ : state) {
    feeder.step(policy);
    updates += policy.update().updates;
  }
  state.counters["updates_per_s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}

void BM_PacUpdate(benchmark::State& state) {
  mthrl::pac::Options o;
  const int width = static_cast<int>(state.range(0));
  o.actor.widths = o.critic.widths =
      state.range(1) == 2 ? std::vector<int>{width, 128} : std::vector<int>{width, width, width};
  o.multi_pass = state.range(2) == 1;
  o.replay.batch_size = 128;
  o.replay.train.start = kWarmup;
  mthrl::pac::PacPolicy policy(o);
  mthrl::PolicySetup setup;
  setup.observation_size = kObservation;
  setup.options = 3;  // left / keep / right, each with a distance
  setup.option_params.assign(3, mthrl::Bounds{{20.0}, {100.0}});
  setup.seed = 1;
  policy.setup(setup);
  run(state, policy);
}
// (width, layers, multi_pass): [256, 128] and [256, 256, 256]; MP-DQN and P-DQN.
BENCHMARK(BM_PacUpdate)
    ->ArgNames({"width", "layers", "multi_pass"})
    ->Args({256, 2, 1})
    ->Args({256, 2, 0})
    ->Args({256, 3, 1})
    ->Unit(benchmark::kMillisecond);

void BM_DqnUpdate(benchmark::State& state) {
  mthrl::dqn::Options o;
  o.q.widths = {256, 256};
  o.dueling = state.range(0) == 1;
  o.replay.batch_size = 128;
  o.replay.train.start = kWarmup;
  mthrl::dqn::DqnPolicy policy(o);
  mthrl::PolicySetup setup;
  setup.observation_size = kObservation;
  setup.options = 9;  // Gen-H-RL: lane left/keep/right x faster/keep/slower
  setup.seed = 1;
  policy.setup(setup);
  run(state, policy);
}
BENCHMARK(BM_DqnUpdate)->ArgNames({"dueling"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
