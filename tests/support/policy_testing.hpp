#pragma once
// Shared by the policy plugins' tests: building a policy (from its options or from a config),
// training it on the double integrator (mthrl/testing/double_integrator.hpp), resuming it, and
// reading its state and parameters as bytes for bit-exact comparisons.
//
//   auto p = testing::make_policy<Td3Learner>(testing::DoubleIntegrator::policy_setup(7), options);
//   auto q = testing::policy_from_config<DqnPolicy>(describe(), "{gamma: 0.9}", setup);
//   EXPECT_GT(testing::trained_greedy_return(*p, 6000), -6.5);
//   auto run = testing::train_straight_and_resumed<Td3Learner>(make, 800, 1500);
//   EXPECT_TRUE(testing::same_state(*run.resumed, *run.straight));

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mthrl/config/schema.hpp"
#include "mthrl/plugin.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/actor_critic_options.hpp"
#include "mthrl/rl/critic_ensemble.hpp"
#include "mthrl/testing/double_integrator.hpp"
#include "support/state_testing.hpp"

namespace mthrl::testing {

// A P built from `args`, set up for `setup`.
template <typename P, typename... Args>
std::unique_ptr<P> make_policy(const PolicySetup& setup, Args&&... args) {
  auto policy = std::make_unique<P>(std::forward<Args>(args)...);
  policy->setup(setup);
  return policy;
}

// The policy `descriptor` creates from `yaml`, checked like a config section, as a P; not set up.
template <typename P>
std::unique_ptr<P> policy_from_config(const PluginDescriptor& descriptor, const std::string& yaml) {
  std::unique_ptr<PluginObject> object = descriptor.create(make_settings(descriptor, yaml));
  P& policy = dynamic_cast<P&>(*object);  // std::bad_cast for another type
  object.release();
  return std::unique_ptr<P>(&policy);
}

// The same, set up for `setup`.
template <typename P>
std::unique_ptr<P> policy_from_config(const PluginDescriptor& descriptor, const std::string& yaml,
                                      const PolicySetup& setup) {
  std::unique_ptr<P> policy = policy_from_config<P>(descriptor, yaml);
  policy->setup(setup);
  return policy;
}

// Everything save_state() writes.
inline std::string state_of(const Policy& policy) {
  std::ostringstream out;
  policy.save_state(out);
  return out.str();
}

// EXPECT_TRUE(testing::same_state(a, b)): both save_state() byte for byte. A failure names the
// sizes and the first byte that differs instead of dumping kilobytes.
inline ::testing::AssertionResult same_state(const Policy& a, const Policy& b) {
  const std::string x = state_of(a), y = state_of(b);
  if (x == y) return ::testing::AssertionSuccess();
  const auto [at, unused] = std::mismatch(x.begin(), x.end(), y.begin(), y.end());
  return ::testing::AssertionFailure() << "states differ: " << x.size() << " and " << y.size()
                                       << " bytes, first at byte " << (at - x.begin());
}

// A restart: `policy`'s state saved, `policy` destroyed, the state loaded into `into` (built like
// it, but with another seed, so that everything must come from the state).
template <typename P>
std::unique_ptr<P> resume(std::unique_ptr<P> policy, std::unique_ptr<P> into) {
  std::istringstream saved(state_of(*policy));
  policy.reset();
  into->load_state(saved);
  return into;
}

// What `policy` does greedily at `observation`, as bytes: its option, parameters, continuous
// action and Q values.
inline std::string greedy_bytes(Policy& policy, std::span<const float> observation) {
  PolicyOutput out;
  policy.act(observation, ActMode::kGreedy, out);
  std::string bytes(reinterpret_cast<const char*>(&out.option), sizeof out.option);
  for (const std::vector<double>* v : {&out.params, &out.continuous, &out.q_values}) {
    bytes.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(double));
  }
  return bytes;
}

// The raw bytes of every parameter of `net` (an nn::Mlp or anything with parameters()).
template <typename Net>
std::string parameter_bytes(const Net& net) {
  std::string bytes;
  for (const auto* p : net.parameters()) {
    bytes.append(reinterpret_cast<const char*>(p->value.data()), p->value.size() * sizeof(float));
  }
  return bytes;
}

// The same over every online critic of an ensemble.
inline std::string critic_bytes(rl::CriticEnsemble& critics) {
  std::string bytes;
  for (int i = 0; i < critics.count(); ++i) bytes += parameter_bytes(critics.online(i));
  return bytes;
}

// ---- The double integrator ----

// Sizes `options` of an off-policy actor-critic (td3, sac) for the double integrator: nets
// [64, 64], Adam at 1e-3, gamma 0.98, batches of 64, 20000 replay rows, a 500-step warm-up.
// It trains in about a second.
inline void use_small_actor_critic(rl::ActorCriticOptions& options) {
  options.actor.widths = options.critic.widths = {64, 64};
  options.actor_adam.lr = options.critic_adam.lr = nn::LrSchedule::constant(1e-3);
  options.replay.gamma = 0.98;
  options.replay.batch_size = 64;
  options.replay.buffer_size = 20'000;
  options.replay.train.start = 500;
}

// Sizes `options` for the state tests: nets [4], batches of 8 from 64 replay rows after a
// 16-step warm-up, so that a trained learner's state is a few kilobytes.
inline void use_tiny_actor_critic(rl::ActorCriticOptions& options) {
  options.actor.widths = options.critic.widths = {4};
  options.replay.batch_size = 8;
  options.replay.buffer_size = 64;
  options.replay.train.start = 16;
}

// `steps` exploring steps from the problem's seed 1, then the mean greedy return from rest at
// x0 = -1, -0.5, 0.5 and 1 (doing nothing returns -31.25).
inline double trained_greedy_return(Policy& policy, int steps) {
  constexpr std::array<double, 4> kStarts = {-1.0, -0.5, 0.5, 1.0};
  testing::DoubleIntegrator env(1);
  testing::run_training(policy, env, steps);
  return testing::greedy_return(policy, kStarts);
}

// `make(seed)`, a set-up policy, after `steps` exploring steps on the double integrator.
template <typename Make>
auto trained_on_double_integrator(const Make& make, std::uint64_t seed, int steps) {
  auto policy = make(seed);
  testing::DoubleIntegrator env(1);
  testing::run_training(*policy, env, steps);
  return policy;
}

// EXPECT_TRUE(testing::bad_states_leave_unchanged(make, "td3 state")): a damaged state of a
// learner trained 40 steps (seed 7) does not load into one trained 20 steps (seed 999), which
// stays as it was (support/state_testing.hpp); `make(seed)` builds a set-up learner.
template <typename Make>
::testing::AssertionResult bad_states_leave_unchanged(const Make& make, std::string_view source) {
  const auto from = trained_on_double_integrator(make, 7, 40);
  const auto into = trained_on_double_integrator(make, 999, 20);
  const std::vector<float> z = {0.3f, -0.2f};
  return bad_states_change_nothing(*into, state_of(*from), source,
                                   [&] { return greedy_bytes(*into, z); });
}

template <typename P>
struct ResumedRun {
  std::unique_ptr<P> straight;  // `total` steps in one go
  std::unique_ptr<P> resumed;   // `split` steps, resume(), the rest on the same problem
};

// Both runs of a resume test, with `make(seed)` building a set-up policy: seed 7 for both runs,
// 999 for the policy the state is loaded into.
template <typename P, typename Make>
ResumedRun<P> train_straight_and_resumed(const Make& make, int split, int total) {
  ResumedRun<P> run{make(7), nullptr};
  testing::DoubleIntegrator env_a(1);
  testing::run_training(*run.straight, env_a, total);
  std::unique_ptr<P> first = make(7);
  testing::DoubleIntegrator env_b(1);
  testing::run_training(*first, env_b, split);
  run.resumed = resume(std::move(first), make(999));
  testing::run_training(*run.resumed, env_b, total - split);
  return run;
}

}  // namespace mthrl::testing
