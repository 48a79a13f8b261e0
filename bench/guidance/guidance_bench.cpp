// Cost of the guidance plugins per call, in the forms a runner calls (guidance.hpp): it pays
// update_and_encode() per low-level step and action_space_into() + build_into() once per
// high-level step (every 1..n_max = 10 low steps); guidance_share_bench sets them against the
// acting control step in the highway env.
//
//   build/release/bench/guidance_bench --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_support.hpp"
#include "mthrl/guidance.hpp"

namespace {

using mthrl_bench::highway_scene;
using mthrl_bench::make;
using mthrl_bench::sample_action;

void BM_Build(benchmark::State& state, const std::string& name, const std::string& yaml,
              double speed) {
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, yaml);
  const auto scene = highway_scene(speed);
  const mthrl::HighAction action = sample_action(*g, scene);
  mthrl::MotionGuidance m;
  for (auto _ : state) {
    g->build_into(action, scene, m);
    benchmark::DoNotOptimize(m.points.data());
  }
}

// The high-level action space at the current state, which the high level needs once per
// high-level step, before build().
void BM_ActionSpace(benchmark::State& state, const std::string& name, const std::string& yaml) {
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, yaml);
  const auto scene = highway_scene();
  mthrl::HighActionSpace space;
  for (auto _ : state) {
    g->action_space_into(scene, space);
    benchmark::DoNotOptimize(space.options.data());
  }
}

// One high-level segment: a fresh copy of the guidance, then 10 low-level steps of 0.1 s of
// ego motion with update_and_encode() each. One low-level step costs 1 / items_per_second (the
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
      g->update_and_encode(m, scene, z);
      benchmark::DoNotOptimize(z.data());
    }
  }
  state.SetItemsProcessed(10 * state.iterations());
}

BENCHMARK_CAPTURE(BM_Build, hybrid_quintic, "hybrid_quintic", "{}", 25.0);
BENCHMARK_CAPTURE(BM_Build, hybrid_quintic_ceres_always, "hybrid_quintic",
                  "{bvp: {skip_feasible_start: false}}", 25.0);
// At 3 m/s the shortest allowed lane change breaks |kappa| <= 1/R0: Ceres lengthens it.
BENCHMARK_CAPTURE(BM_Build, hybrid_quintic_curvature_active, "hybrid_quintic", "{}", 3.0);
BENCHMARK_CAPTURE(BM_Build, discrete, "discrete", "{speed_options: true}", 25.0);
BENCHMARK_CAPTURE(BM_Build, continuous, "continuous", "{}", 25.0);
BENCHMARK_CAPTURE(BM_ActionSpace, hybrid_quintic, "hybrid_quintic", "{}");
BENCHMARK_CAPTURE(BM_ActionSpace, discrete, "discrete", "{speed_options: true}");
BENCHMARK_CAPTURE(BM_ActionSpace, continuous, "continuous", "{}");
BENCHMARK_CAPTURE(BM_UpdateEncode, hybrid_quintic, "hybrid_quintic");
BENCHMARK_CAPTURE(BM_UpdateEncode, discrete, "discrete");
BENCHMARK_CAPTURE(BM_UpdateEncode, continuous, "continuous");

}  // namespace

BENCHMARK_MAIN();
