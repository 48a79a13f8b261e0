// The guidance's share of one ACTING control step of MTHRL-H's low level in the highway env, per
// guidance plugin, measured in situ (a separate program: Google Benchmark's CSV output wants the
// same counters for every benchmark).
//
//   build/release/bench/guidance_share_bench --benchmark_min_time=2 --benchmark_repetitions=3
//
// A control step is what the runner pays when acting: the guidance's calls, the normalised
// observation, the low-level actor ([256, 128], tanh) on z = (s, G_u) and env.step(). Per
// high-level period of n_max = 10 steps the guidance pays action_space() and build() once,
// update() on the 9 later steps and encode() on every step, through the calls that write into
// the runner's objects (action_space_into, build_into, update_and_encode). Timing each call would
// cost about as much as the calls (40 ns per clock read here), so each iteration runs the control
// steps of 32 periods from one env snapshot (Env::save_state) with the guidance, keeping every
// encoding it wrote, and again copying those encodings into z instead of calling it. That run sees
// the same z, so the actor picks the same actions and the env does the same work: the difference of
// the two batches is what the guidance costs inside the loop, caches included. Both are clocked
// with the thread's CPU time (other processes do not count), after an untimed run from the same
// snapshot, in alternating order (see the loop).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "floor_guidance.hpp"
#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/tape.hpp"
#include "mthrl/rl/rng.hpp"
#include "support/thread_clock.hpp"

namespace {

using mthrl_bench::make;
using mthrl_bench::thread_seconds;

constexpr int kPeriod = 10;   // n_max low-level steps per high-level step
constexpr int kPeriods = 32;  // periods per clocked batch

// What a runner keeps across control steps and hands to the guidance to write into.
struct GuidanceSlots {
  mthrl::HighActionSpace space;
  mthrl::HighAction action;
  mthrl::MotionGuidance guidance;
};

// The guidance's calls at low-level step `step` of a period, on `scene`, the way the runner makes
// them (guidance.hpp): the action space, the high-level action and the build into its slots at
// the first step, then update() and encode() fused.
void guidance_calls(const mthrl::Guidance& g, const mthrl::DrivingScene& scene, int step,
                    GuidanceSlots& slots, std::span<float> encoding) {
  if (step == 0) {
    g.action_space_into(scene, slots.space);
    mthrl_bench::pick_action(slots.space, slots.action);
    g.build_into(slots.action, scene, slots.guidance);
    g.encode(slots.guidance, encoding);
  } else {
    g.update_and_encode(slots.guidance, scene, encoding);
  }
}

// The control steps of kPeriods periods from the env's current state; an episode's end resets
// the env with the next seed and starts a fresh period. With `guidance`, each step calls it and
// appends the encoding it wrote to `encodings`; without, each step copies the next stored
// encoding into z instead. Returns the number of steps.
class ControlLoop {
 public:
  ControlLoop(mthrl::Env& env, mthrl::nn::Mlp& actor, std::size_t s_size, std::size_t g_size)
      : env_(env),
        actor_(actor),
        s_size_(s_size),
        g_size_(g_size),
        z_(1, static_cast<Eigen::Index>(s_size + g_size)) {}

  int run(const mthrl::Guidance* guidance, std::vector<float>& encodings, std::uint64_t& seed) {
    int steps = 0;
    for (int p = 0; p < kPeriods; ++p) {
      for (int step = 0; step < kPeriod; ++step) {
        float* tail = z_.data() + s_size_;
        float* stored = encodings.data() + static_cast<std::size_t>(steps) * g_size_;
        if (guidance != nullptr) {
          guidance_calls(*guidance, env_.scene(), step, guidance_state_, {tail, g_size_});
          std::copy(tail, tail + g_size_, stored);
        } else {
          std::copy(stored, stored + g_size_, tail);
        }
        ++steps;
        env_.observe_normalised({z_.data(), s_size_});
        tape_.clear();
        const auto a = actor_.forward(tape_.input(z_)).value();
        action_[0] = 0.1 * a(0, 0);
        action_[1] = a(0, 1);
        if (env_.step(action_).done()) {
          env_.reset(++seed);
          break;
        }
      }
    }
    return steps;
  }

 private:
  mthrl::Env& env_;
  mthrl::nn::Mlp& actor_;
  std::size_t s_size_;
  std::size_t g_size_;
  mthrl::nn::Tape tape_;
  mthrl::nn::Matrix z_;
  std::vector<double> action_ = std::vector<double>(2, 0.0);
  GuidanceSlots guidance_state_;
};

void BM_ActingShare(benchmark::State& state, const std::string& name, const std::string& yaml) {
  std::shared_ptr<mthrl::Env> env;
  try {
    env = make<mthrl::Env>(mthrl::PluginKind::kEnv, "highway", "{}");
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("highway env unavailable: ") + e.what()).c_str());
    return;
  }
  const std::shared_ptr<mthrl::Guidance> g =
      name == "floor" ? std::make_shared<mthrl_bench::FloorGuidance>()
                      : make<mthrl::Guidance>(mthrl::PluginKind::kGuidance, name, yaml);
  const std::size_t s_size = env->spec().observation_size;
  const auto z_size = static_cast<int>(s_size + g->encoding_size());
  mthrl::rl::Rng rng(1);
  mthrl::nn::Mlp actor(mthrl::nn::MlpSpec{.widths = {z_size, 256, 128, 2},
                                          .output_activation = mthrl::nn::Activation::kTanh},
                       rng);
  ControlLoop loop(*env, actor, s_size, g->encoding_size());
  std::vector<float> encodings(static_cast<std::size_t>(kPeriod * kPeriods) * g->encoding_size());
  std::uint64_t seed = 0;
  env->reset(seed);
  double with_seconds = 0, without_seconds = 0;
  std::int64_t steps = 0;

  // Each iteration: from a snapshot, one untimed run with the guidance records the encodings;
  // then the timed runs with and without it, each from the snapshot, in alternating order (the
  // first run after a restore is measurably slower than the second: alternating cancels that).
  bool with_first = true;
  for (auto _ : state) {
    std::ostringstream snapshot_out;
    env->save_state(snapshot_out);
    const std::string snapshot = snapshot_out.str();
    const std::uint64_t seed_at_start = seed;
    const auto timed_run = [&](bool with_guidance, int& ran) {
      std::istringstream in(snapshot);
      env->load_state(in);
      seed = seed_at_start;
      const double start = thread_seconds();
      ran = loop.run(with_guidance ? g.get() : nullptr, encodings, seed);
      return thread_seconds() - start;
    };
    int recorded = 0, ran_with = 0, ran_without = 0;
    timed_run(true, recorded);
    const std::uint64_t seed_after = seed;
    double with = 0, without = 0;
    if (with_first) {
      with = timed_run(true, ran_with);
      without = timed_run(false, ran_without);
    } else {
      without = timed_run(false, ran_without);
      with = timed_run(true, ran_with);
    }
    with_first = !with_first;
    if (ran_with != recorded || ran_without != recorded || seed != seed_after) {
      state.SkipWithError("the run without guidance took another course");
      return;
    }
    with_seconds += with;
    without_seconds += without;
    steps += recorded;
  }
  const double guidance_seconds = with_seconds - without_seconds;
  state.counters["guidance_share"] = guidance_seconds / with_seconds;
  state.counters["control_step_ns"] = 1e9 * with_seconds / static_cast<double>(steps);
  state.counters["guidance_ns_per_step"] = 1e9 * guidance_seconds / static_cast<double>(steps);
}

BENCHMARK_CAPTURE(BM_ActingShare, hybrid_quintic, "hybrid_quintic", "{}");
BENCHMARK_CAPTURE(BM_ActingShare, discrete, "discrete", "{speed_options: true}");
BENCHMARK_CAPTURE(BM_ActingShare, continuous, "continuous", "{}");
// The lower bound of any guidance of 21 points (floor_guidance.hpp).
BENCHMARK_CAPTURE(BM_ActingShare, floor, "floor", "");

}  // namespace

BENCHMARK_MAIN();
