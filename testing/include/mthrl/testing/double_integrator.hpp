#pragma once
// A 1-D double integrator, the small control problem of the continuous learners' tests and
// benchmarks: position x, velocity v, acceleration command u in [-1, 1], dt = 0.1 s,
//
//   x += v dt,  v += u dt,   reward = -(x^2 + 0.01 u^2),   50 steps, then truncated.
//
// Episodes start at rest at x0 ~ U(-1, 1) from the problem's own seeded stream; doing nothing
// from x0 = 1 returns -50. run_training() plays a policy on it in the runner's call order.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mthrl/policy.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::testing {

class DoubleIntegrator {
 public:
  static constexpr double kDt = 0.1;
  static constexpr int kHorizon = 50;

  explicit DoubleIntegrator(std::uint64_t seed) : rng_(seed) { reset(); }

  static PolicySetup policy_setup(std::uint64_t seed) {
    PolicySetup s;
    s.observation_size = 2;
    s.continuous = {{-1.0}, {1.0}};
    s.seed = seed;
    return s;
  }

  void reset() { reset_at(rng_.uniform(-1.0, 1.0)); }
  void reset_at(double x0) { x_ = x0, v_ = 0, t_ = 0; }
  std::span<const float> observation() {
    obs_ = {static_cast<float>(x_), static_cast<float>(v_)};
    return obs_;
  }
  // Returns the reward; done() after kHorizon steps (a truncation, never terminal).
  double step(double u) {
    u = u < -1 ? -1 : (u > 1 ? 1 : u);
    const double reward = -(x_ * x_ + 0.01 * u * u);
    x_ += v_ * kDt;
    v_ += u * kDt;
    ++t_;
    return reward;
  }
  bool done() const { return t_ >= kHorizon; }

 private:
  rl::Rng rng_;
  double x_ = 0, v_ = 0;
  int t_ = 0;
  std::array<float, 2> obs_{};
};

// `steps` exploring steps of `policy`: act, step, observe, update, as the runner does; episodes
// reset when truncated.
inline void run_training(Policy& policy, DoubleIntegrator& env, int steps) {
  PolicyOutput out;
  std::vector<float> obs;
  for (int i = 0; i < steps; ++i) {
    const std::span<const float> now = env.observation();
    obs.assign(now.begin(), now.end());
    policy.act(obs, ActMode::kExplore, out);
    const double reward = env.step(out.continuous.at(0));
    const std::span<const float> next = env.observation();
    Transition t{obs, out, reward, next, false, env.done(), 1};
    policy.observe(t);
    policy.update();
    if (env.done()) env.reset();
  }
}

// The mean greedy return over episodes starting at each of `starts`.
inline double greedy_return(Policy& policy, std::span<const double> starts) {
  DoubleIntegrator env(0);
  PolicyOutput out;
  double total = 0;
  for (const double x0 : starts) {
    env.reset_at(x0);
    while (!env.done()) {
      policy.act(env.observation(), ActMode::kGreedy, out);
      total += env.step(out.continuous.at(0));
    }
  }
  return total / static_cast<double>(starts.size());
}

}  // namespace mthrl::testing
