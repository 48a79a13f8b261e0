#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "sac_learner.hpp"
#include "support/policy_testing.hpp"

namespace mthrl::sac {
namespace {

// Small nets and a short warm-up, as in td3's tests, and a low starting temperature.
SacOptions small() {
  SacOptions o;
  testing::use_small_actor_critic(o);
  o.alpha_adam.lr = nn::LrSchedule::constant(1e-3);
  o.initial_alpha = 0.1;
  return o;
}

std::unique_ptr<SacLearner> make(const SacOptions& o, std::uint64_t seed = 7) {
  return testing::make_policy<SacLearner>(testing::DoubleIntegrator::policy_setup(seed), o);
}

// Doing nothing returns -31.25 (see td3_test.cpp); with seed 7 and 6000 steps SAC reaches -6.04.
TEST(PolicySac, LearnsTheDoubleIntegrator) {
  auto p = make(small());
  EXPECT_GT(testing::trained_greedy_return(*p, 6000), -7.0);
}

// Tiny nets with set weights on observations (z, 0): actor mean 0.5 z, log-std log 0.3;
// Q0'(z, a) = z + 2 a, Q1'(z, a) = 0.5 z + a + 0.3; alpha = 0.2.
TEST(PolicySac, SoftTargetMatchesHandComputation) {
  SacOptions o;
  o.actor.widths = o.critic.widths = {};  // no hidden layers
  o.replay.gamma = 0.9;
  o.initial_alpha = 0.2;
  auto p = make(o, 5);
  p->actor().weight(0).value << 0.5f, 0.0f, 0.0f, 0.0f;  // 2 x 2: [z, v] -> [mean, log_std]
  p->actor().bias(0).value << 0.0f, static_cast<float>(std::log(0.3));
  p->critics().target(0).weight(0).value << 1.0f, 0.0f, 2.0f;
  p->critics().target(0).bias(0).value << 0.0f;
  p->critics().target(1).weight(0).value << 0.5f, 0.0f, 1.0f;
  p->critics().target(1).bias(0).value << 0.3f;
  rl::TaggedBatch b;
  b.rows.next_observation.resize(2, 2);
  b.rows.next_observation << 1.0f, 0.0f, -2.0f, 0.0f;
  b.rows.reward.resize(2, 1);
  b.rows.reward << 1.0f, -0.5f;
  b.rows.terminated = nn::Matrix::Zero(2, 1);
  b.rows.steps.resize(2, 1);
  b.rows.steps << 1.0f, 2.0f;
  b.sequence = {0, 1};
  nn::Matrix y;
  p->compute_targets(b, y);
  rl::Rng eps(rl::derive_seed(5, "update"));  // the learner's stream, one draw per row
  const std::array<double, 2> z = {1.0, -2.0}, r = {1.0, -0.5}, discount = {0.9, 0.81};
  for (int i = 0; i < 2; ++i) {
    const double e = eps.normal();
    const double u = 0.5 * z[i] + 0.3 * e;
    const double a = std::tanh(u);
    const double log_pi =
        -0.5 * e * e - std::log(0.3) - 0.5 * std::log(2 * std::numbers::pi) - std::log(1 - a * a);
    const double v = std::min(z[i] + 2 * a, 0.5 * z[i] + a + 0.3) - 0.2 * log_pi;
    EXPECT_NEAR(y(i, 0), r[i] + discount[i] * v, 1e-4) << i;
  }
}

TEST(PolicySac, ActorUpdateRaisesTheSoftValueAndLeavesTheCriticsUntouched) {
  SacOptions o = small();
  o.auto_alpha = false;
  auto p = make(o);
  testing::DoubleIntegrator env(1);
  // Just past the 500-step warm-up, while the tanh policy is far from saturating: a trained
  // double-integrator policy sits at +-1, where the actor's gradient vanishes and a few steps
  // change the loss less than the eps noise.
  testing::run_training(*p, env, 520);
  const rl::TaggedBatch batch = p->sample_batch();
  const std::string critics_before = testing::critic_bytes(p->critics());
  // The loss returned is the one before the step. Each call draws other eps, so single losses
  // are noisy: compare the mean of the first three with the mean of three after 20 steps.
  auto mean_of_three = [&] {
    double sum = 0;
    for (int i = 0; i < 3; ++i) sum += p->train_actor_and_alpha(batch);
    return sum / 3;
  };
  const double before = mean_of_three();
  for (int i = 0; i < 20; ++i) p->train_actor_and_alpha(batch);
  const double after = mean_of_three();
  EXPECT_LT(after, before);  // loss = mean(alpha log pi - min Q): the soft value rises
  EXPECT_TRUE(testing::critic_bytes(p->critics()) == critics_before);  // bytes: no dump
}

TEST(PolicySac, AutomaticTemperatureFallsWhenTheEntropyIsHigh) {
  auto p = make(small());
  testing::DoubleIntegrator env(1);
  testing::run_training(*p, env, 600);
  const double a0 = p->alpha();
  const rl::TaggedBatch batch = p->sample_batch();
  p->train_actor_and_alpha(batch);
  // A fresh actor's log-std is about 0: entropy ~1.4 > -1 = target, so alpha decreases.
  EXPECT_LT(p->alpha(), a0);
}

TEST(PolicySac, ResumedTrainingIsBitIdentical) {
  const SacOptions o = small();
  const auto run = testing::train_straight_and_resumed<SacLearner>(
      [&](std::uint64_t seed) { return make(o, seed); }, 800, 1500);
  EXPECT_TRUE(testing::same_state(*run.resumed, *run.straight));
}

// A damaged state (cut at any byte, a flipped bit, an entry missing or extra) does not load and
// leaves the learner as it was: same state, same greedy actions (support/state_testing.hpp).
TEST(PolicySac, BadStatesChangeNothing) {
  SacOptions o;
  testing::use_tiny_actor_critic(o);
  EXPECT_TRUE(testing::bad_states_leave_unchanged([&](std::uint64_t seed) { return make(o, seed); },
                                                  "sac state"));
}

TEST(PolicySac, DescriptorReadsEveryKey) {
  const auto p = testing::policy_from_config<SacLearner>(
      describe(), "{actor: {hidden: [8]}, initial_alpha: 0.5}",
      testing::DoubleIntegrator::policy_setup(1));
  EXPECT_EQ(p->actor().num_layers(), 2);
  EXPECT_EQ(p->actor().output_size(), 2);  // mean and log-std
  EXPECT_NEAR(p->alpha(), 0.5, 1e-6);
}

}  // namespace
}  // namespace mthrl::sac
