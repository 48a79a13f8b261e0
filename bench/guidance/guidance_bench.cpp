// Cost of the guidance plugins per call, against the cost of one acting control step of
// MTHRL-H's low level in the highway env: update() + encode() of the guidance, a forward pass of
// the actor MLP on z = (s, G_u) and env.step(). The runner pays update() + encode() per low-level
// step and build() once per high-level step (every 1..n_max = 10 low steps).
//
//   build-guidance/bench/guidance_bench --benchmark_min_time=0.3

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mthrl/config/schema.hpp"
#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/tape.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/tracking/straight_road_scene.hpp"

namespace {

// Loads the plugin files one by one, so an unfinished plugin elsewhere cannot stop the bench.
mthrl::Registry& registry() {
  static mthrl::Registry* r = [] {
    auto* reg = new mthrl::Registry(mthrl::Registry::Options{
        .plugin_dirs = {}, .use_environment = false, .use_default_dir = false});
    for (const char* name :
         {"mthrl_guidance_hybrid_quintic.so", "mthrl_guidance_discrete.so",
          "mthrl_guidance_continuous.so", "mthrl_env_highway.so", "mthrl_policy_td3.so"}) {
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
// 2 control steps, is not counted, so the guidance's share computed from this is an upper bound.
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

// One TRAINING control step of MTHRL-H's low level, as the runner will pay it: the guidance
// (built every 10 steps, else updated; encoded every step), the td3 learner with the authors'
// prototype settings (actor/critic [256, 128], batch 128, a gradient step every 2 control
// steps) acting, observing and updating, and env.step(). The time spent in guidance calls is
// clocked inside the same loop; counter `guidance_share` is its fraction of the whole step.
void BM_ControlStepTraining(benchmark::State& state) {
  std::shared_ptr<mthrl::Env> env;
  std::shared_ptr<mthrl::Policy> low;
  try {
    env = make<mthrl::Env>(mthrl::PluginKind::kEnv, "highway", "{}");
    low = make<mthrl::Policy>(mthrl::PluginKind::kPolicy, "td3",
                              "{actor: {hidden: [256, 128]}, critic: {hidden: [256, 128]}, "
                              "batch_size: 128, train: {start: 500, every: 2}}");
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("highway or td3 unavailable: ") + e.what()).c_str());
    return;
  }
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, "hybrid_quintic", "{}");
  const std::size_t s_size = env->spec().observation_size;
  const std::size_t z_size = s_size + g->encoding_size();
  low->setup({.observation_size = z_size,
              .continuous = {env->spec().action.low, env->spec().action.high},
              .seed = 3});
  std::vector<float> z(z_size), z_next(z_size);
  mthrl::PolicyOutput out;
  mthrl::MotionGuidance m;
  std::uint64_t seed = 0;
  int step = 0;
  double guidance_seconds = 0;
  env->reset(seed);
  auto control_step = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    if (step++ % 10 == 0) {
      m = g->build(sample_action(*g, env->scene()), env->scene());
    } else {
      g->update(m, env->scene());
    }
    g->encode(m, {z.data() + s_size, g->encoding_size()});
    guidance_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    env->observe_normalised({z.data(), s_size});
    low->act(z, mthrl::ActMode::kExplore, out);
    const mthrl::StepResult r = env->step(out.continuous);
    env->observe_normalised({z_next.data(), s_size});
    std::copy(z.begin() + s_size, z.end(), z_next.begin() + s_size);
    low->observe({.observation = z,
                  .action = out,
                  .reward = r.reward,
                  .next_observation = z_next,
                  .terminated = r.terminated,
                  .truncated = r.truncated});
    low->update();
    if (r.done()) {
      env->reset(++seed);
      step = 0;
    }
  };
  // Fill the replay past the warm-up so that every timed step is a steady-state one.
  for (int i = 0; i < 600; ++i) control_step();
  guidance_seconds = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) control_step();
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state.counters["guidance_share"] = guidance_seconds / total;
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
BENCHMARK(BM_ControlStepTraining);

}  // namespace

BENCHMARK_MAIN();
