#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "dqn_policy.hpp"
#include "mthrl/config/error.hpp"
#include "support/policy_testing.hpp"

namespace mthrl::dqn {
namespace {

std::unique_ptr<DqnPolicy> make(const std::string& yaml, int observation_size, int options,
                                std::uint64_t seed) {
  PolicySetup setup;
  setup.observation_size = observation_size;
  setup.options = options;
  setup.seed = seed;
  return testing::policy_from_config<DqnPolicy>(describe(), yaml, setup);
}

// A contextual bandit: context c (one-hot of 3) and option k pay kReward[c][k]; the best option
// differs per context. One-step episodes.
constexpr std::array<std::array<double, 3>, 3> kReward = {
    {{1.0, 0.0, 0.2}, {0.0, 0.3, 1.0}, {0.1, 1.0, 0.0}}};
constexpr std::array<int, 3> kBest = {0, 2, 1};

const char* kBanditConfig =
    "{q: {hidden: [32], lr: 0.003}, batch_size: 32, train: {start: 64}, "
    "epsilon: {initial: 1.0, final: 0.05, decay_steps: 800}, target: {tau: 0.05}}";

std::vector<float> context(int c) {
  std::vector<float> s(3, 0.0f);
  s[c] = 1.0f;
  return s;
}

// Runs steps [begin, end) of the bandit: the context of step t is t % 3.
void run_bandit(DqnPolicy& policy, int begin, int end) {
  PolicyOutput out;
  for (int t = begin; t < end; ++t) {
    const std::vector<float> s = context(t % 3);
    policy.act(s, ActMode::kExplore, out);
    Transition tr;
    tr.observation = s;
    tr.action = out;
    tr.reward = kReward[t % 3][out.option];
    tr.next_observation = s;
    tr.terminated = true;
    policy.observe(tr);
    policy.update();
  }
}

void expect_solves_bandit(const std::string& yaml) {
  auto policy = make(yaml, 3, 3, 1);
  run_bandit(*policy, 0, 1500);
  PolicyOutput out;
  for (int c = 0; c < 3; ++c) {
    policy->act(context(c), ActMode::kGreedy, out);
    EXPECT_EQ(out.option, kBest[c]) << "context " << c;
    ASSERT_EQ(out.q_values.size(), 3u);
    EXPECT_NEAR(out.q_values[kBest[c]], 1.0, 0.1) << "context " << c;
  }
}

TEST(PolicyDqn, SolvesContextualBanditWithinBudget) { expect_solves_bandit(kBanditConfig); }

TEST(PolicyDqn, DuelingSolvesContextualBanditWithinBudget) {
  std::string yaml = kBanditConfig;
  yaml.insert(yaml.find("hidden"), "dueling: true, ");
  expect_solves_bandit(yaml);
}

// Q(s) = s * w + b with one observation feature and two options: no hidden layer.
void set_linear(QNetwork& net, float w0, float w1, float b0, float b1) {
  nn::Mlp& mlp = net.parts()[0];
  mlp.weight(0).value << w0, w1;
  mlp.bias(0).value << b0, b1;
}

rl::ReplayBatch hand_batch() {
  rl::ReplayBatch b;
  b.observation.resize(3, 1);
  b.observation << 0, 0, 0;
  b.next_observation.resize(3, 1);
  b.next_observation << 1, 2, -1;
  b.reward.resize(3, 1);
  b.reward << 0.5, -1, 2;
  b.terminated.resize(3, 1);
  b.terminated << 0, 0, 1;
  b.steps.resize(3, 1);
  b.steps << 1, 3, 1;
  b.option.resize(3);
  b.option << 0, 1, 0;
  return b;
}

TEST(PolicyDqn, DoubleTargetsByHand) {
  auto policy = make("{q: {hidden: [1]}, gamma: 0.9}", 1, 2, 0);
  Options o = policy->options();
  o.q.widths = {};
  DqnPolicy linear(o);
  linear.setup(
      {.observation_size = 1, .options = 2, .option_params = {}, .continuous = {}, .seed = 0});
  set_linear(linear.q(), 1, -1, 0, 0.5);       // online: Q(s') = (s', 0.5 - s')
  set_linear(linear.q_target(), 2, 3, 1, -2);  // target: (2 s' + 1, 3 s' - 2)
  nn::Matrix y;
  linear.compute_targets(hand_batch(), y);
  // s' = 1: online (1, -0.5) picks 0 -> target 3;   y = 0.5 + 0.9 * 3
  // s' = 2: online (2, -1.5) picks 0 -> target 5;   y = -1 + 0.9^3 * 5
  // terminal: y = r = 2
  EXPECT_FLOAT_EQ(y(0, 0), 0.5f + 0.9f * 3);
  EXPECT_FLOAT_EQ(y(1, 0), static_cast<float>(-1 + 0.729 * 5));
  EXPECT_FLOAT_EQ(y(2, 0), 2.0f);

  // Plain DQN takes the target net's own max: s' = 1 -> max(3, 1) = 3; s' = 2 -> max(5, 4) = 5;
  // a point where they differ: s' = -1 gives online (-1, 1.5) -> option 1, target (-1, -5).
  o.double_q = false;
  DqnPolicy plain(o);
  plain.setup(
      {.observation_size = 1, .options = 2, .option_params = {}, .continuous = {}, .seed = 0});
  set_linear(plain.q(), 1, -1, 0, 0.5);
  set_linear(plain.q_target(), 2, 3, 1, -2);
  rl::ReplayBatch b = hand_batch();
  b.terminated(2, 0) = 0;
  plain.compute_targets(b, y);
  EXPECT_FLOAT_EQ(y(2, 0), 2.0f + 0.9f * -1);  // max(-1, -5)
  linear.compute_targets(b, y);
  EXPECT_FLOAT_EQ(y(2, 0), 2.0f + 0.9f * -5);  // online picks 1, target says -5
}

TEST(PolicyDqn, DuelingCombinesValueAndCentredAdvantage) {
  auto policy = make("{q: {hidden: [4], dueling: true}}", 2, 3, 5);
  std::vector<nn::Mlp>& parts = policy->q().parts();
  ASSERT_EQ(parts.size(), 3u);
  nn::Tape tape;
  nn::Matrix s(1, 2);
  s << 0.3f, -0.7f;
  const nn::Var x = tape.input(s);
  const nn::Var features = parts[0].forward(x);
  const float v = parts[1].forward(features).value()(0, 0);
  const auto a = parts[2].forward(features).value();
  const float mean_a = (a(0, 0) + a(0, 1) + a(0, 2)) / 3;
  PolicyOutput out;
  policy->act(std::vector<float>{0.3f, -0.7f}, ActMode::kGreedy, out);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(out.q_values[k], v + a(0, k) - mean_a, 1e-6);
}

TEST(PolicyDqn, SaveLoadContinueIsBitIdenticalToUninterrupted) {
  const std::string yaml = std::string(kBanditConfig);
  auto straight = make(yaml, 3, 3, 7);
  run_bandit(*straight, 0, 400);

  auto first = make(yaml, 3, 3, 7);
  run_bandit(*first, 0, 200);
  auto resumed = testing::resume(std::move(first), make(yaml, 3, 3, 99));
  run_bandit(*resumed, 200, 400);

  EXPECT_EQ(testing::parameter_bytes(straight->q()), testing::parameter_bytes(resumed->q()));
  EXPECT_EQ(testing::parameter_bytes(straight->q_target()),
            testing::parameter_bytes(resumed->q_target()));
  PolicyOutput a, b;
  for (int i = 0; i < 20; ++i) {  // same exploration stream
    straight->act(context(i % 3), ActMode::kExplore, a);
    resumed->act(context(i % 3), ActMode::kExplore, b);
    EXPECT_EQ(a.option, b.option);
  }
  // Networks, Adam moments, replay, RNG, counters.
  EXPECT_TRUE(testing::same_state(*straight, *resumed));
}

// A damaged state (cut at any byte, a flipped bit, an entry missing or extra) does not load and
// leaves the learner as it was: same state, same greedy actions (support/state_testing.hpp).
TEST(PolicyDqn, BadStatesChangeNothing) {
  const std::string yaml =
      "{q: {hidden: [4]}, batch_size: 8, buffer_size: 64, n_step: 2, train: {start: 16}}";
  auto source = make(yaml, 3, 3, 7);
  run_bandit(*source, 0, 40);
  auto target = make(yaml, 3, 3, 999);
  run_bandit(*target, 0, 20);
  EXPECT_TRUE(testing::bad_states_change_nothing(
      *target, testing::state_of(*source), "dqn state",
      [&] { return testing::greedy_bytes(*target, context(1)); }));
}

TEST(PolicyDqn, HardTargetUpdatesCopyEveryPeriod) {
  auto policy = make(
      "{q: {hidden: [8]}, batch_size: 4, train: {start: 4}, target: {update: hard, period: 3}}", 3,
      3, 2);
  const std::string initial = testing::parameter_bytes(policy->q_target());
  run_bandit(*policy, 0, 5);  // 2 updates: no copy yet
  EXPECT_EQ(testing::parameter_bytes(policy->q_target()), initial);
  run_bandit(*policy, 5, 6);  // third update: copied
  EXPECT_EQ(testing::parameter_bytes(policy->q_target()), testing::parameter_bytes(policy->q()));
}

TEST(PolicyDqn, RejectsBadSetupAndConfig) {
  const auto policy = testing::policy_from_config<DqnPolicy>(describe(), "{}");
  PolicyOutput out;
  EXPECT_THROW(policy->act(std::vector<float>{1}, ActMode::kGreedy, out), std::logic_error);
  EXPECT_THROW(
      policy->setup(
          {.observation_size = 3, .options = 0, .option_params = {}, .continuous = {}, .seed = 0}),
      std::invalid_argument);
  EXPECT_THROW(make_settings(describe(), "{gamma: 1.5}"), ConfigError);
  EXPECT_THROW(
      describe().create(make_settings(describe(), "{q: {lr_final: 0, lr_decay_steps: -1}}")),
      ConfigError);
}

}  // namespace
}  // namespace mthrl::dqn
