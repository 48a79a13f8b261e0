// Cost of the guidance plugins per call, against the cost of one control step of the highway
// env (when that plugin can make an env). Per low-level step the runner pays update() +
// encode(); build() once per high-level step (every 1..n_max = 10 low steps).
//
//   build-guidance/bench/guidance_bench --benchmark_min_time=0.2

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mthrl/config/schema.hpp"
#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/tracking/straight_road_scene.hpp"

namespace {

// Loads the plugin files one by one, so an unfinished plugin elsewhere cannot stop the bench.
mthrl::Registry& registry() {
  static mthrl::Registry* r = [] {
    auto* reg = new mthrl::Registry(mthrl::Registry::Options{
        .plugin_dirs = {}, .use_environment = false, .use_default_dir = false});
    for (const char* name : {"mthrl_guidance_hybrid_quintic.so", "mthrl_guidance_discrete.so",
                             "mthrl_guidance_continuous.so", "mthrl_env_highway.so"}) {
      const std::filesystem::path file = std::filesystem::path(MTHRL_PLUGIN_DIR) / name;
      if (std::filesystem::exists(file)) reg->load(file);
    }
    return reg;
  }();
  return *r;
}

template <class T>
std::shared_ptr<T> make(mthrl::PluginKind kind, const std::string& name, const std::string& yaml) {
  const mthrl::PluginInfo& info = registry().find(kind, name);
  return registry().create<T>(name, mthrl::make_settings(*info.descriptor, yaml));
}

// The ego in the middle of three lanes, at 25 m/s unless told, with a slight heading.
mthrl::tracking::StraightRoadScene highway_scene(double speed = 25) {
  mthrl::tracking::StraightRoadScene scene(3, 4.0);
  scene.ego_state().x = 100;
  scene.ego_state().y = 4.3;
  scene.ego_state().heading = 0.02;
  scene.ego_state().speed = speed;
  scene.refresh_lanes();
  return scene;
}

// Lane change to the right at mid-range distance (option 2 of every plugin but continuous).
mthrl::HighAction sample_action(const mthrl::Guidance& g, const mthrl::DrivingScene& scene) {
  const mthrl::HighActionSpace space = g.action_space(scene);
  const int option = space.options.size() > 1 ? 2 : 0;
  mthrl::HighAction a{option, {}};
  for (std::size_t i = 0; i < space.options[option].low.size(); ++i) {
    a.params.push_back(0.5 * (space.options[option].low[i] + space.options[option].high[i]));
  }
  return a;
}

void BM_Build(benchmark::State& state, const std::string& name, const std::string& yaml,
              double speed) {
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, yaml);
  const auto scene = highway_scene(speed);
  const mthrl::HighAction action = sample_action(*g, scene);
  for (auto _ : state) benchmark::DoNotOptimize(g->build(action, scene));
}

void BM_UpdateEncode(benchmark::State& state, const std::string& name) {
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, "{}");
  auto scene = highway_scene();
  const mthrl::MotionGuidance fresh = g->build(sample_action(*g, scene), scene);
  std::vector<float> z(g->encoding_size());
  int step = 0;
  mthrl::MotionGuidance m = fresh;
  for (auto _ : state) {
    // One 0.1 s low-level step of ego motion; a new guidance every 10 steps, outside the timing.
    if (++step % 10 == 0) {
      state.PauseTiming();
      scene = highway_scene();
      m = fresh;
      state.ResumeTiming();
    }
    scene.ego_state().x += 2.5;
    scene.ego_state().y += 0.04;
    scene.set_time(scene.time() + 0.1);
    g->update(m, scene);
    g->encode(m, z);
    benchmark::DoNotOptimize(z.data());
  }
}

void BM_HighwayControlStep(benchmark::State& state) {
  std::shared_ptr<mthrl::Env> env;
  try {
    env = make<mthrl::Env>(mthrl::PluginKind::kEnv, "highway", "{}");
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("highway env unavailable: ") + e.what()).c_str());
    return;
  }
  std::uint64_t seed = 0;
  env->reset(seed);
  const std::vector<double> action(env->spec().action.size(), 0.0);
  for (auto _ : state) {
    if (env->step(action).done()) env->reset(++seed);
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
BENCHMARK(BM_HighwayControlStep);

}  // namespace

BENCHMARK_MAIN();
