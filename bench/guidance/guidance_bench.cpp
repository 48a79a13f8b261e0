// Cost of the guidance plugins per call, against the cost of one acting control step of
// MTHRL-H's low level in the highway env: update() + encode() of the guidance, a forward pass of
// the actor MLP on z = (s, G_u) and env.step(). The runner pays update() + encode() per low-level
// step and build() once per high-level step (every 1..n_max = 10 low steps).
//
//   build/release/bench/guidance_bench --benchmark_min_time=0.3

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/tape.hpp"

namespace {

using mthrl_bench::highway_scene;
using mthrl_bench::make;
using mthrl_bench::sample_action;

void BM_Build(benchmark::State& state, const std::string& name, const std::string& yaml,
              double speed) {
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, yaml);
  const auto scene = highway_scene(speed);
  const mthrl::HighAction action = sample_action(*g, scene);
  for (auto _ : state) benchmark::DoNotOptimize(g->build(action, scene));
}

// One high-level segment: a fresh copy of the guidance, then 10 low-level steps of 0.1 s of
// ego motion with update() + encode() each. One low-level step costs 1 / items_per_second (the
// copy included, as a runner pays it too).
void BM_UpdateEncode(benchmark::State& state, const std::string& name) {
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, "{}");
  const auto start = highway_scene();
  const mthrl::MotionGuidance fresh = g->build(sample_action(*g, start), start);
  std::vector<float> z(g->encoding_size());
  auto scene = start;
  mthrl::MotionGuidance m;
  for (auto _ : state) {
    scene.ego_state() = start.ego();
    m = fresh;
    for (int step = 1; step <= 10; ++step) {
      scene.ego_state().x += 2.5;
      scene.ego_state().y += 0.04;
      scene.set_time(0.1 * step);
      g->update(m, scene);
      g->encode(m, z);
      benchmark::DoNotOptimize(z.data());
    }
  }
  state.SetItemsProcessed(10 * state.iterations());
}

// One acting control step in the highway env (paper scenario, defaults): a hybrid guidance
// built every 10 steps and updated otherwise, then, with range(0) = 1, encode() and the
// low-level actor ([256, 128], tanh) on z = (normalised state, encoding), and env.step().
// range(0) = 0 leaves out the encoding and the actor. Learning, which adds a train step every
// 2 control steps, is not counted here: guidance_training_bench measures the training step.
void BM_ControlStep(benchmark::State& state) {
  std::shared_ptr<mthrl::Env> env;
  try {
    env = make<mthrl::Env>(mthrl::PluginKind::kEnv, "highway", "{}");
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("highway env unavailable: ") + e.what()).c_str());
    return;
  }
  const bool with_policy = state.range(0) != 0;
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, "hybrid_quintic", "{}");
  const std::size_t s_size = env->spec().observation_size;
  const std::size_t z_size = s_size + g->encoding_size();
  std::mt19937_64 rng(1);
  mthrl::nn::Mlp actor(mthrl::nn::MlpSpec{.widths = {static_cast<int>(z_size), 256, 128, 2},
                                          .output_activation = mthrl::nn::Activation::kTanh},
                       rng);
  mthrl::nn::Tape tape;
  mthrl::nn::Matrix z(1, z_size);
  std::vector<double> action(2, 0.0);
  std::uint64_t seed = 0;
  env->reset(seed);
  mthrl::MotionGuidance m;
  int step = 0;
  for (auto _ : state) {
    if (step++ % 10 == 0) {
      m = g->build(sample_action(*g, env->scene()), env->scene());
    } else {
      g->update(m, env->scene());
    }
    if (with_policy) {
      env->observe_normalised({z.data(), s_size});
      g->encode(m, {z.data() + s_size, g->encoding_size()});
      tape.clear();
      const auto a = actor.forward(tape.input(z)).value();
      action[0] = 0.1 * a(0, 0);
      action[1] = a(0, 1);
    }
    if (env->step(action).done()) {
      env->reset(++seed);
      step = 0;
    }
  }
}

BENCHMARK_CAPTURE(BM_Build, hybrid_quintic, "hybrid_quintic", "{}", 25.0);
BENCHMARK_CAPTURE(BM_Build, hybrid_quintic_ceres_always, "hybrid_quintic",
                  "{bvp: {skip_feasible_start: false}}", 25.0);
// At 3 m/s the shortest allowed lane change breaks |kappa| <= 1/R0: Ceres lengthens it.
BENCHMARK_CAPTURE(BM_Build, hybrid_quintic_curvature_active, "hybrid_quintic", "{}", 3.0);
BENCHMARK_CAPTURE(BM_Build, discrete, "discrete", "{speed_options: true}", 25.0);
BENCHMARK_CAPTURE(BM_Build, continuous, "continuous", "{}", 25.0);
BENCHMARK_CAPTURE(BM_UpdateEncode, hybrid_quintic, "hybrid_quintic");
BENCHMARK_CAPTURE(BM_UpdateEncode, discrete, "discrete");
BENCHMARK_CAPTURE(BM_UpdateEncode, continuous, "continuous");
BENCHMARK(BM_ControlStep)->ArgName("with_actor")->Arg(1)->Arg(0);

}  // namespace

BENCHMARK_MAIN();
