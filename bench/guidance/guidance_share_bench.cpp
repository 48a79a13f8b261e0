// The guidance's share of one ACTING control step of MTHRL-H's low level in the highway env, per
// guidance plugin, both clocked in the same run (a separate program: Google Benchmark's CSV output
// wants the same counters for every benchmark).
//
//   build/release/bench/guidance_share_bench --benchmark_min_time=2 --benchmark_repetitions=3
//
// A control step is what the runner pays when acting: the guidance's calls, the normalised
// observation, the low-level actor ([256, 128], tanh) on z = (s, G_u) and env.step(). Per
// high-level period of n_max = 10 steps the guidance pays action_space() and build() once,
// update() on the 9 later steps and encode() on every step. Timing each of those calls with the
// clock would cost about as much as the calls themselves (40 ns per steady_clock read here), so
// the control steps of 32 periods are clocked as one batch while the ego state and time the
// guidance saw are recorded; then the same guidance calls are replayed on those states (the lane
// geometry comes from the live env) and clocked as a second batch. Both clocks are the thread's
// CPU time, so that other processes on a loaded machine do not count. Counter guidance_share is
// the replay's time over the control steps' time (which include the guidance calls). Caveat: the
// replay runs with warm caches, where in the control loop the actor's weights (0.1-0.4 MB)
// evict the guidance's data between calls.

#include <benchmark/benchmark.h>
#include <time.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/tape.hpp"

namespace {

using mthrl_bench::make;
using mthrl_bench::sample_action;

constexpr int kPeriod = 10;   // n_max low-level steps per high-level step
constexpr int kPeriods = 32;  // periods per clocked batch

// The live scene with the ego and the time replaced by recorded ones. The guidance plugins read
// only ego(), time() and the lane geometry, which does not change.
class ReplayScene final : public mthrl::DrivingScene {
 public:
  explicit ReplayScene(const mthrl::DrivingScene& live) : live_(live) {}
  void set(const mthrl::VehicleState& ego, double time) { ego_ = ego, time_ = time; }

  int lane_count() const override { return live_.lane_count(); }
  double lane_width(int lane) const override { return live_.lane_width(lane); }
  double speed_limit(int lane) const override { return live_.speed_limit(lane); }
  mthrl::Frenet to_frenet(int lane, double x, double y) const override {
    return live_.to_frenet(lane, x, y);
  }
  void from_frenet(int lane, mthrl::Frenet f, double* x, double* y) const override {
    live_.from_frenet(lane, f, x, y);
  }
  double lane_heading(int lane, double s) const override { return live_.lane_heading(lane, s); }
  const mthrl::VehicleState& ego() const override { return ego_; }
  std::span<const mthrl::VehicleState> vehicles() const override { return live_.vehicles(); }
  std::optional<mthrl::VehicleState> neighbour(int lane, mthrl::Side side) const override {
    return live_.neighbour(lane, side);
  }
  double ego_centre_offset() const override { return live_.ego_centre_offset(); }
  double ttc_to_leader(int lane, double cap) const override {
    return live_.ttc_to_leader(lane, cap);
  }
  mthrl::Violation violation() const override { return live_.violation(); }
  mthrl::VehicleState predict(int index, double dt) const override {
    return live_.predict(index, dt);
  }
  double time() const override { return time_; }

 private:
  const mthrl::DrivingScene& live_;
  mthrl::VehicleState ego_;
  double time_ = 0;
};

// What the guidance saw at one control step.
// The thread's CPU time [s].
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Seen {
  mthrl::VehicleState ego;
  double time = 0;
  int step = 0;  // in its period
};

// The guidance's calls at low-level step `step` of a period, on `scene`.
void guidance_calls(const mthrl::Guidance& g, const mthrl::DrivingScene& scene, int step,
                    mthrl::MotionGuidance& m, std::span<float> encoding) {
  if (step == 0) {
    m = g.build(sample_action(g, scene), scene);
  } else {
    g.update(m, scene);
  }
  g.encode(m, encoding);
}

void BM_ActingShare(benchmark::State& state, const std::string& name, const std::string& yaml) {
  std::shared_ptr<mthrl::Env> env;
  try {
    env = make<mthrl::Env>(mthrl::PluginKind::kEnv, "highway", "{}");
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("highway env unavailable: ") + e.what()).c_str());
    return;
  }
  const auto g = make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, yaml);
  const std::size_t s_size = env->spec().observation_size;
  const std::size_t z_size = s_size + g->encoding_size();
  std::mt19937_64 rng(1);
  mthrl::nn::Mlp actor(mthrl::nn::MlpSpec{.widths = {static_cast<int>(z_size), 256, 128, 2},
                                          .output_activation = mthrl::nn::Activation::kTanh},
                       rng);
  mthrl::nn::Tape tape;
  mthrl::nn::Matrix z(1, z_size);
  std::vector<double> action(2, 0.0);
  std::vector<Seen> seen(kPeriod * kPeriods);
  std::vector<float> replayed(g->encoding_size());
  std::uint64_t seed = 0;
  env->reset(seed);
  mthrl::MotionGuidance m, replay;
  ReplayScene replay_scene(env->scene());
  double control_seconds = 0, guidance_seconds = 0;
  std::int64_t steps = 0;

  for (auto _ : state) {
    // The control steps, clocked as one batch; an episode's end starts a fresh period.
    int recorded = 0;
    const double t0 = cpu_seconds();
    for (int p = 0; p < kPeriods; ++p) {
      for (int step = 0; step < kPeriod; ++step) {
        const mthrl::DrivingScene& scene = env->scene();
        seen[recorded++] = {scene.ego(), scene.time(), step};
        guidance_calls(*g, scene, step, m, {z.data() + s_size, g->encoding_size()});
        env->observe_normalised({z.data(), s_size});
        tape.clear();
        const auto a = actor.forward(tape.input(z)).value();
        action[0] = 0.1 * a(0, 0);
        action[1] = a(0, 1);
        if (env->step(action).done()) {
          env->reset(++seed);
          break;
        }
      }
    }
    const double t1 = cpu_seconds();
    // The same guidance calls again, on the recorded states.
    for (int i = 0; i < recorded; ++i) {
      replay_scene.set(seen[i].ego, seen[i].time);
      guidance_calls(*g, replay_scene, seen[i].step, replay, replayed);
    }
    benchmark::DoNotOptimize(replayed.data());
    const double t2 = cpu_seconds();
    control_seconds += t1 - t0;
    guidance_seconds += t2 - t1;
    steps += recorded;
  }
  state.counters["guidance_share"] = guidance_seconds / control_seconds;
  state.counters["control_step_ns"] = 1e9 * control_seconds / static_cast<double>(steps);
  state.counters["guidance_ns_per_step"] = 1e9 * guidance_seconds / static_cast<double>(steps);
}

BENCHMARK_CAPTURE(BM_ActingShare, hybrid_quintic, "hybrid_quintic", "{}");
BENCHMARK_CAPTURE(BM_ActingShare, discrete, "discrete", "{speed_options: true}");
BENCHMARK_CAPTURE(BM_ActingShare, continuous, "continuous", "{}");

}  // namespace

BENCHMARK_MAIN();
