// How often hybrid_quintic's build needs Ceres in the paper scenario: the curvature bound
// (minimum turning radius R0) is active only for short, slow manoeuvres, and such a build costs
// 61-72 us instead of 0.17 us (guidance_bench). A separate program: its counters differ from the
// other benches'.
//
//   build/bench/guidance_curvature_frequency_bench
//
// Each iteration drives one episode of the highway env's paper scenario (seeded by its index):
// IDM + Stanley (the rule policy) tracks the guidance, rebuilt every 10 steps from a uniformly
// random option and distance within the action space, the high-level behaviour of an untrained
// policy. A build needed Ceres when the path it returns is longer than the distance asked
// (hybrid_quintic lengthens the path until the turning radius is R0; README.md).
// Counters: builds, ceres_share (of builds), min_build_speed (the ego's lowest speed at a build;
// the bound binds below about 5 m/s) and build_ns (mean cost of a build, clocked in the loop).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "bench_support.hpp"
#include "mthrl/env.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/scene_consumer.hpp"

namespace {

using mthrl_bench::make;

// A uniformly random option, and a distance uniform within its bounds.
void random_action(const mthrl::HighActionSpace& space, mthrl::rl::Rng& rng,
                   mthrl::HighAction& out) {
  out.option = rng.uniform_int(static_cast<int>(space.options.size()));
  const mthrl::Bounds& bounds = space.options[out.option].params;
  out.params.assign(1, rng.uniform(bounds.low[0], bounds.high[0]));
}

void BM_PaperScenarioBuilds(benchmark::State& state) {
  std::shared_ptr<mthrl::Env> env;
  std::shared_ptr<mthrl::Policy> low;
  try {
    env = make<mthrl::Env>(mthrl::PluginKind::kEnv, "highway", "{scenario: paper}");
    low = make<mthrl::Policy>(mthrl::PluginKind::kPolicy, "rule", "{controller: idm_stanley}");
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("highway or rule unavailable: ") + e.what()).c_str());
    return;
  }
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, "hybrid_quintic", "{}");
  low->setup({.observation_size = 1,
              .continuous = {env->spec().action.low, env->spec().action.high},
              .seed = 1});
  mthrl::MotionGuidance guidance;
  dynamic_cast<mthrl::SceneConsumer&>(*low).bind_scene(&env->scene(), &guidance);
  std::vector<float> encoding(g->encoding_size()), unused(1);
  mthrl::HighActionSpace space;
  mthrl::HighAction action;
  mthrl::PolicyOutput out;
  mthrl::rl::Rng rng(5);
  std::int64_t builds = 0, ceres = 0;
  double build_seconds = 0, min_speed = 1e9;
  std::uint64_t episode = 0;
  for (auto _ : state) {
    env->reset(episode++);
    for (int step = 0;; ++step) {
      if (step % 10 == 0) {
        g->action_space_into(env->scene(), space);
        random_action(space, rng, action);
        const auto start = std::chrono::steady_clock::now();
        g->build_into(action, env->scene(), guidance);
        build_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++builds;
        // The distance was drawn within its bounds, so the build did not clamp it.
        if (guidance.action.params[0] > action.params[0] + 1e-9) ++ceres;
        min_speed = std::min(min_speed, env->scene().ego().speed);
      } else {
        g->update_and_encode(guidance, env->scene(), encoding);
      }
      low->act(unused, mthrl::ActMode::kGreedy, out);
      if (env->step(out.continuous).done()) break;
    }
  }
  state.counters["builds"] = static_cast<double>(builds);
  state.counters["ceres_share"] = static_cast<double>(ceres) / static_cast<double>(builds);
  state.counters["min_build_speed"] = min_speed;
  state.counters["build_ns"] = 1e9 * build_seconds / static_cast<double>(builds);
}

BENCHMARK(BM_PaperScenarioBuilds)->Iterations(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
