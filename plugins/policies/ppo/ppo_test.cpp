#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "ppo_learner.hpp"
#include "support/policy_testing.hpp"

namespace mthrl::ppo {
namespace {

PpoOptions small() {
  PpoOptions o;
  o.actor.widths = o.critic.widths = {32, 32};
  o.adam.lr = nn::LrSchedule::constant(1e-3);
  o.log_std_init = -0.5;
  o.rollout = 1000;
  o.epochs = 10;
  o.minibatches = 8;
  o.gamma = 0.98;
  o.value_coef = 0.5;
  return o;
}

std::unique_ptr<PpoLearner> make(const PpoOptions& o, std::uint64_t seed = 7) {
  return testing::make_policy<PpoLearner>(testing::DoubleIntegrator::policy_setup(seed), o);
}

// Doing nothing returns -31.25 averaged over the four starts (see td3_test.cpp) and the
// untrained greedy policy -48.17; with seed 7 and 40 rollouts of 1000 steps PPO reaches -5.48.
TEST(PolicyPpo, LearnsTheDoubleIntegrator) {
  auto p = make(small());
  EXPECT_GT(testing::trained_greedy_return(*p, 40'000), -6.0);
}

// Time limits are not terminal: the rollout keeps V(z') of a truncated step, which GAE
// bootstraps from (the arithmetic itself is tested in tests/rl/rollout_buffer_test.cpp).
TEST(PolicyPpo, StoresTheSampledActionItsLogProbAndBothValues) {
  PpoOptions o = small();
  o.log_std_init = 0.5;  // wide enough that samples leave [-1, 1]
  auto p = make(o);
  const std::vector<float> z = {0.5f, -0.2f}, z2 = {0.4f, -0.1f};
  PolicyOutput greedy, out;
  p->act(z, ActMode::kGreedy, greedy);
  const double m = greedy.continuous[0];  // bounds [-1, 1]: unit = physical
  do {
    p->act(z, ActMode::kExplore, out);
  } while (std::abs(out.continuous[0]) < 1.0);  // deterministic for the seed
  p->observe(Transition{z, out, -1.0, z2, false, true, 1});
  PolicyOutput corrected = out;
  corrected.continuous[0] = 0.3;  // e.g. a safety correction: not the sample
  p->act(z, ActMode::kExplore, out);
  p->observe(Transition{z, corrected, -1.0, z2, false, false, 1});

  rl::RolloutBatch b;
  const std::vector<int> rows = {0, 1};
  p->rollout().gather(rows, b);
  const float u = b.action(0, 0);
  EXPECT_GT(std::abs(u), 1.0f);  // the unclipped sample, executed clipped
  EXPECT_FLOAT_EQ(b.action(1, 0), 0.3f);
  for (int i = 0; i < 2; ++i) {
    const double e = (b.action(i, 0) - m) / std::exp(0.5);
    EXPECT_NEAR(b.log_prob(i, 0), -0.5 * e * e - 0.5 - 0.5 * std::log(2 * std::numbers::pi), 1e-5);
  }
  // R = A + V(z) = r + gamma V(z') for a one-step truncated episode: the critic's values.
  nn::Tape tape;
  nn::Matrix both(2, 2);
  both << z[0], z[1], z2[0], z2[1];
  const nn::Matrix v = p->critic().forward(tape.input(both)).value();
  rl::RolloutBuffer copy = p->rollout();
  copy.compute_gae(o.gamma, o.gae_lambda);
  EXPECT_NEAR(copy.value_target(0), -1.0 + o.gamma * v(1, 0), 1e-5);
}

TEST(PolicyPpo, ResumedTrainingIsBitIdentical) {
  // Saved after one update and 300 steps of the next rollout; the resumed run crosses the
  // update at step 2000.
  const PpoOptions o = small();
  const auto run = testing::train_straight_and_resumed<PpoLearner>(
      [&](std::uint64_t seed) { return make(o, seed); }, 1300, 2500);
  EXPECT_TRUE(testing::same_state(*run.resumed, *run.straight));
  PolicyOutput a, b;
  const std::vector<float> z = {0.3f, 0.1f};
  run.straight->act(z, ActMode::kExplore, a);
  run.resumed->act(z, ActMode::kExplore, b);
  EXPECT_EQ(a.continuous, b.continuous);
}

TEST(PolicyPpo, UpdatesOnlyWhenTheRolloutIsFull) {
  PpoOptions o = small();
  o.rollout = 100;
  o.epochs = 3;
  o.minibatches = 4;
  auto p = make(o);
  testing::DoubleIntegrator env(1);
  testing::run_training(*p, env, 99);
  EXPECT_EQ(p->update().updates, 0);
  EXPECT_EQ(p->rollout().size(), 99);
  testing::run_training(*p, env, 1);  // its update() trains and empties the rollout
  EXPECT_EQ(p->rollout().size(), 0);
}

TEST(PolicyPpo, DescriptorHasTheSpecDefaultsAndReadsEveryKey) {
  const Settings d = make_settings(describe(), "{}");
  EXPECT_EQ(d.integer("rollout"), 8192);
  EXPECT_EQ(d.integer("epochs"), 32);
  EXPECT_EQ(d.integer("minibatches"), 16);
  EXPECT_EQ(d.real("optimizer.lr"), 4e-4);
  EXPECT_EQ(d.real("value_coef"), 0.25);
  EXPECT_EQ(d.real("entropy_coef"), 0.0);
  EXPECT_EQ(d.real("gamma"), 0.95);
  EXPECT_EQ(d.real("gae_lambda"), 0.95);
  EXPECT_EQ(d.string("actor.activation"), "leaky_relu");
  const auto p = testing::policy_from_config<PpoLearner>(
      describe(), "{actor: {hidden: [8]}, log_std_init: -2, rollout: 64}",
      testing::DoubleIntegrator::policy_setup(1));
  EXPECT_EQ(p->actor().num_layers(), 2);
  EXPECT_EQ(p->actor().spec().output_activation, nn::Activation::kTanh);
  EXPECT_EQ(p->critic().num_layers(), 3);
  EXPECT_EQ(p->log_std().value(0, 0), -2.0f);
  EXPECT_EQ(p->rollout().capacity(), 64);
}

}  // namespace
}  // namespace mthrl::ppo
