// The guidance's share of one TRAINING control step, clocked in the same loop (a separate
// program: Google Benchmark's CSV output wants the same counters for every benchmark).
//
//   build/release/bench/guidance_training_bench --benchmark_min_time=2 --benchmark_repetitions=3

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "bench_support.hpp"
#include "mthrl/env.hpp"
#include "mthrl/policy.hpp"

namespace {

using mthrl_bench::make;

// One TRAINING control step of MTHRL-H's low level, as the runner will pay it: the guidance
// (action space and build every 10 steps, else update; encoded every step; in the forms that
// write into the runner's objects), the td3 learner with the authors'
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
  mthrl::HighActionSpace space;
  mthrl::HighAction action;
  mthrl::MotionGuidance m;
  std::uint64_t seed = 0;
  int step = 0;
  double guidance_seconds = 0;
  env->reset(seed);
  auto control_step = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    const std::span<float> encoding(z.data() + s_size, g->encoding_size());
    if (step++ % 10 == 0) {
      g->action_space_into(env->scene(), space);
      mthrl_bench::pick_action(space, action);
      g->build_into(action, env->scene(), m);
      g->encode(m, encoding);
    } else {
      g->update_and_encode(m, env->scene(), encoding);
    }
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

BENCHMARK(BM_ControlStepTraining);

}  // namespace

BENCHMARK_MAIN();
