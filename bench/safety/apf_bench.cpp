// The cost of the APF safety module (plugins/safety/apf) on the paper's highway scenario: the
// risk severity K of one guidance (21 path points against the 6 neighbours, Eq. 21-22), the
// high-level correction over the 3 options (Eq. 8-9: 3 candidate builds and 4 risks), the
// low-level correction (Eq. 10 without a Q^l: the IDM + Stanley prior), and, as the baseline of
// the same run, one build of the guidance.
//
//   build/release/bench/apf_bench --benchmark_min_time=1
//
// Targets (issue #13): K under 1 us, the high correction under 5 us. Its share of a training
// step is runner_bench's share_safety on MTHRL-HS.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/high_action_map.hpp"
#include "mthrl/runner/runner.hpp"

namespace {

using mthrl::runner::Hierarchy;

int count_neighbours(const mthrl::DrivingScene& scene) {
  int n = 0;
  const int lane = scene.ego().lane;
  for (int l = lane - 1; l <= lane + 1; ++l) {
    for (mthrl::Side side : {mthrl::Side::kFront, mthrl::Side::kRear}) {
      n += scene.neighbour(l, side).has_value() ? 1 : 0;
    }
  }
  return n;
}

// MTHRL-HS's env, guidance and safety module (K_th tiny, so that every correction acts), the env
// run for 5 s with a zero action so that traffic surrounds the ego on every side.
struct Scenario {
  mthrl::Registry registry{mthrl::Registry::Options{
      .plugin_dirs = {MTHRL_PLUGIN_DIR}, .use_environment = false, .use_default_dir = false}};
  Hierarchy h;
  mthrl::HighActionSpace space;
  mthrl::runner::HighActionMap map;
  mthrl::PolicyOutput selected;
  mthrl::MotionGuidance guidance;
  int neighbours = 0;

  Scenario() {
    registry.discover();
    const std::filesystem::path config =
        std::filesystem::path(MTHRL_SOURCE_DIR) / "configs" / "mthrl_hs.yaml";
    const mthrl::ExperimentConfig c = mthrl::validate_experiment(
        mthrl::compose_config(config, {"safety.threshold=1e-9"}), registry);
    h = mthrl::runner::make_hierarchy(c, registry);
    h.safety->setup({.action = h.env->spec().action});
    h.safety->begin_episode(0, mthrl::ActMode::kGreedy);
    // The first seed whose ego has all six neighbours after 5 s.
    std::vector<double> zero(h.env->spec().action.size(), 0.0);
    for (std::uint64_t seed = 1; neighbours < 6; ++seed) {
      h.env->reset(seed);
      for (int i = 0; i < 50 && !h.env->step(zero).done(); ++i) {
      }
      neighbours = count_neighbours(h.env->scene());
    }
    const mthrl::DrivingScene& scene = h.env->scene();
    h.guidance->action_space_into(scene, space);
    map = mthrl::runner::HighActionMap(space);
    selected.option = 1;
    selected.params.assign(map.value_count(), 0.0);
    selected.mean_params = selected.params;
    selected.q_values = {1.0, 2.0, 3.0};
    map.to_action(selected, space, action);
    h.guidance->build_into(action, scene, guidance);
  }

  mthrl::HighAction action;
};

Scenario& scenario() {
  static Scenario s;
  return s;
}

// The same counters on every benchmark (the CSV reporter needs them all in each row): the scene
// that they measure.
void describe_scene(benchmark::State& state) {
  const Scenario& s = scenario();
  state.counters["points"] = static_cast<double>(s.guidance.points.size());
  state.counters["neighbours"] = s.neighbours;
  state.counters["K"] = s.h.safety->risk(s.guidance, s.h.env->scene()).severity;
}

void BM_BuildGuidance(benchmark::State& state) {
  Scenario& s = scenario();
  mthrl::MotionGuidance g;
  for (auto _ : state) {
    s.h.guidance->build_into(s.action, s.h.env->scene(), g);
    benchmark::DoNotOptimize(g.points.data());
  }
  describe_scene(state);
}
BENCHMARK(BM_BuildGuidance);

void BM_Risk(benchmark::State& state) {
  Scenario& s = scenario();
  mthrl::RiskReport report;
  for (auto _ : state) {
    s.h.safety->risk_into(s.guidance, s.h.env->scene(), report);
    benchmark::DoNotOptimize(report);  // not the double: GCC may write a register's bits back
  }
  describe_scene(state);
}
BENCHMARK(BM_Risk);

void BM_HighCorrection(benchmark::State& state) {
  Scenario& s = scenario();
  const mthrl::DrivingScene& scene = s.h.env->scene();
  const mthrl::HighCorrectionInput in{
      .scene = scene,
      .selected = s.selected,
      .space = s.space,
      .guidance = s.guidance,
      .to_action = [&](int o, std::span<const double> v,
                       mthrl::HighAction& out) { s.map.to_action(o, v, s.space, out); },
      .build = [&](const mthrl::HighAction& a,
                   mthrl::MotionGuidance& out) { s.h.guidance->build_into(a, scene, out); }};
  mthrl::HighCorrection out;
  for (auto _ : state) {
    s.h.safety->correct_high(in, out);
    benchmark::DoNotOptimize(out.action.option);
  }
  if (!out.active) state.SkipWithError("the high correction did not act");
  describe_scene(state);
}
BENCHMARK(BM_HighCorrection);

void BM_LowCorrectionToThePrior(benchmark::State& state) {
  Scenario& s = scenario();
  std::vector<double> action(2, 0.0);
  for (auto _ : state) {
    action = {0.1, 1.0};
    benchmark::DoNotOptimize(
        s.h.safety->correct_low({.scene = s.h.env->scene(), .guidance = &s.guidance}, action));
  }
  describe_scene(state);
}
BENCHMARK(BM_LowCorrectionToThePrior);

}  // namespace

BENCHMARK_MAIN();
