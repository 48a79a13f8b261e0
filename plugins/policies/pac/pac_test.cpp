#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "mthrl/config/error.hpp"
#include "pac_test_support.hpp"

namespace mthrl::pac {
namespace {

// A hybrid contextual bandit: 2 one-hot contexts, 3 options with one parameter in [0, 10] each.
// Option k in context c pays base[c][k] - 2 e^2, e = (p - target[c][k]) / 5 (the error in the
// normalised [-1, 1] units). Best: context 0 -> option 1 at p = 7; context 1 -> option 0 at p = 3.
constexpr std::array<std::array<double, 3>, 2> kBase = {{{0.5, 1.0, 0.2}, {1.0, 0.3, 0.6}}};
constexpr std::array<std::array<double, 3>, 2> kTarget = {{{2, 7, 5}, {3, 5, 8}}};
constexpr std::array<int, 2> kBest = {1, 0};

PolicySetup bandit_setup(std::uint64_t seed) {
  PolicySetup s;
  s.observation_size = 2;
  s.options = 3;
  s.option_params.assign(3, Bounds{{0.0}, {10.0}});
  s.seed = seed;
  return s;
}

double reward(int c, int k, double p) {
  const double e = (p - kTarget[c][k]) / 5;
  return kBase[c][k] - 2 * e * e;
}

std::vector<float> context(int c) {
  return c == 0 ? std::vector<float>{1, 0} : std::vector<float>{0, 1};
}

void run_bandit(PacPolicy& policy, int begin, int end) {
  PolicyOutput out;
  for (int t = begin; t < end; ++t) {
    const int c = t % 2;
    const std::vector<float> s = context(c);
    policy.act(s, ActMode::kExplore, out);
    Transition tr;
    tr.observation = s;
    tr.action = out;
    tr.reward = reward(c, out.option, out.params[out.option]);
    tr.next_observation = s;
    tr.terminated = true;
    policy.observe(tr);
    policy.update();
  }
}

const char* kBanditConfig =
    "{actor: {hidden: [32], lr: 0.001}, critic: {hidden: [64], lr: 0.003}, batch_size: 32, "
    "train: {start: 64}, target: {tau: 0.05}, epsilon: {decay_steps: 1500}, "
    "param_noise: {decay_steps: 1500}}";

void expect_solves_bandit(const std::string& yaml, int steps) {
  auto policy = make_pac(yaml, bandit_setup(3));
  run_bandit(*policy, 0, steps);
  PolicyOutput out;
  for (int c = 0; c < 2; ++c) {
    policy->act(context(c), ActMode::kGreedy, out);
    const int k = kBest[c];
    EXPECT_EQ(out.option, k) << "context " << c;
    ASSERT_EQ(out.params.size(), 3u);
    ASSERT_EQ(out.q_values.size(), 3u);
    EXPECT_NEAR(out.params[k], kTarget[c][k], 0.5) << "context " << c;
    EXPECT_NEAR(out.q_values[k], 1.0, 0.1) << "context " << c;
  }
}

TEST(PolicyPac, MultiPassInvertingGradientsSolvesHybridBandit) {
  expect_solves_bandit(kBanditConfig, 3000);
}

TEST(PolicyPac, MultiPassTanhSolvesHybridBandit) {
  std::string yaml = kBanditConfig;
  yaml.insert(1, "bounds: tanh, ");
  expect_solves_bandit(yaml, 3000);
}

TEST(PolicyPac, PdqnSolvesHybridBandit) {
  std::string yaml = kBanditConfig;
  yaml.insert(1, "architecture: pdqn, ");
  expect_solves_bandit(yaml, 3000);
}

TEST(PolicyPac, ExploresWithinBoundsAndGreedyIsDeterministic) {
  auto policy = make_pac(kBanditConfig, bandit_setup(1));
  PolicyOutput a, b;
  for (int i = 0; i < 200; ++i) {
    policy->act(context(i % 2), ActMode::kExplore, a);
    for (double p : a.params) {
      EXPECT_GE(p, 0.0);
      EXPECT_LE(p, 10.0);
    }
  }
  policy->act(context(0), ActMode::kGreedy, a);
  policy->act(context(0), ActMode::kGreedy, b);
  EXPECT_EQ(a.params, b.params);
  EXPECT_EQ(a.q_values, b.q_values);
}

TEST(PolicyPac, SaveLoadContinueIsBitIdenticalToUninterrupted) {
  auto straight = make_pac(kBanditConfig, bandit_setup(5));
  run_bandit(*straight, 0, 300);
  auto first = make_pac(kBanditConfig, bandit_setup(5));
  run_bandit(*first, 0, 150);
  auto resumed = testing::resume(std::move(first), make_pac(kBanditConfig, bandit_setup(77)));
  run_bandit(*resumed, 150, 300);

  EXPECT_EQ(testing::parameter_bytes(straight->actor()),
            testing::parameter_bytes(resumed->actor()));
  EXPECT_EQ(testing::parameter_bytes(straight->critic()),
            testing::parameter_bytes(resumed->critic()));
  EXPECT_EQ(testing::parameter_bytes(straight->critic_target()),
            testing::parameter_bytes(resumed->critic_target()));
  // Networks, targets, Adam moments, replay, RNG, counters.
  EXPECT_TRUE(testing::same_state(*straight, *resumed));
}

// A damaged state (cut at any byte, a flipped bit, an entry missing or extra) does not load and
// leaves the learner as it was: same state, same greedy actions (support/state_testing.hpp).
TEST(PolicyPac, BadStatesChangeNothing) {
  const std::string yaml =
      "{actor: {hidden: [4]}, critic: {hidden: [4]}, batch_size: 8, buffer_size: 64, "
      "train: {start: 16}}";
  auto source = make_pac(yaml, bandit_setup(7));
  run_bandit(*source, 0, 40);
  auto target = make_pac(yaml, bandit_setup(999));
  run_bandit(*target, 0, 20);
  EXPECT_TRUE(testing::bad_states_change_nothing(
      *target, testing::state_of(*source), "pac state",
      [&] { return testing::greedy_bytes(*target, context(1)); }));
}

TEST(PolicyPac, RejectsBadSetupAndConfig) {
  PolicySetup no_bounds = bandit_setup(0);
  no_bounds.option_params.clear();
  EXPECT_THROW(make_pac("{}", no_bounds), std::invalid_argument);
  EXPECT_THROW(make_settings(describe(), "{architecture: single}"), ConfigError);
  EXPECT_THROW(make_settings(describe(), "{param_noise: {initial: -1}}"), ConfigError);
  auto policy = make_pac("{}", bandit_setup(0));
  Transition bad;
  const std::vector<float> s = {1, 0};
  bad.observation = s;
  bad.next_observation = s;
  bad.action.option = 3;
  bad.action.params = {1, 2, 3};
  EXPECT_THROW(policy->observe(bad), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::pac
