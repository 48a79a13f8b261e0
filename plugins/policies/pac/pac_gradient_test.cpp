// The computations of pac against hand-computed values: targets, the actor's gradient path,
// inverting gradients and the zero coupling of multi-pass.

#include <gtest/gtest.h>

#include <cmath>

#include "inverting_gradients.hpp"
#include "mthrl/rl/rng.hpp"
#include "pac_test_support.hpp"

namespace mthrl::pac {
namespace {

// One observation feature, two options with one parameter each in [-1, 1].
PolicySetup tiny_setup() {
  PolicySetup s;
  s.observation_size = 1;
  s.options = 2;
  s.option_params.assign(2, Bounds{{-1.0}, {1.0}});
  return s;
}

// Linear nets (no hidden layer): actor x = tanh(0.5 s, -s + 0.2); critic rows [s, x0, x1].
void set_tiny_weights(nn::Mlp& actor, nn::Mlp& critic) {
  actor.weight(0).value << 0.5f, -1.0f;
  actor.bias(0).value << 0.0f, 0.2f;
  critic.weight(0).value << 1, 2, 3, -1, -2, 4;
  critic.bias(0).value << 0.1f, -0.3f;
}

std::unique_ptr<PacPolicy> tiny(const std::string& architecture) {
  return make_pac("{architecture: " + architecture +
                      ", bounds: tanh, gamma: 0.9, actor: {hidden: [1]}, critic: {hidden: [1]}}",
                  tiny_setup());
}

rl::ReplayBatch tiny_batch() {
  rl::ReplayBatch b;
  b.observation = nn::Matrix::Zero(2, 1);
  b.action = nn::Matrix::Zero(2, 2);
  b.next_observation.resize(2, 1);
  b.next_observation << 1.0f, -2.0f;
  b.reward.resize(2, 1);
  b.reward << 0.5f, -1.0f;
  b.terminated = nn::Matrix::Zero(2, 1);
  b.steps.resize(2, 1);
  b.steps << 1, 2;
  b.option.setZero(2);
  return b;
}

// Swaps a policy's nets for linear ones with the tiny weights (targets too).
struct LinearPac {
  explicit LinearPac(const std::string& architecture) : policy(tiny(architecture)) {
    rl::Rng rng(0);
    nn::MlpSpec a{.widths = {1, 2}, .output_activation = nn::Activation::kTanh};
    nn::MlpSpec q{.widths = {3, 2}};
    policy->actor_target() = nn::Mlp(a, rng);
    policy->critic_target() = nn::Mlp(q, rng);
    set_tiny_weights(policy->actor_target(), policy->critic_target());
  }
  std::unique_ptr<PacPolicy> policy;
};

double expected_target(double r, double discount, double s, bool multi_pass) {
  const double x0 = std::tanh(0.5 * s), x1 = std::tanh(-s + 0.2);
  // Multi-pass: pass k sees only x_k; P-DQN: both parameters in one pass.
  const double q0 = s + 3 * x0 - 2 * (multi_pass ? 0 : x1) + 0.1;
  const double q1 = 2 * s - (multi_pass ? 0 : x0) + 4 * x1 - 0.3;
  return r + discount * std::max(q0, q1);
}

TEST(PolicyPacMath, CriticTargetsByHandMultiPassAndPdqn) {
  for (const bool multi_pass : {true, false}) {
    LinearPac pac(multi_pass ? "multi_pass" : "pdqn");
    nn::Matrix y;
    pac.policy->compute_targets(tiny_batch(), y);
    EXPECT_NEAR(y(0, 0), expected_target(0.5, 0.9, 1.0, multi_pass), 1e-6);
    EXPECT_NEAR(y(1, 0), expected_target(-1.0, 0.81, -2.0, multi_pass), 1e-6);  // gamma^2
    rl::ReplayBatch terminal = tiny_batch();
    terminal.terminated(0, 0) = 1;
    pac.policy->compute_targets(terminal, y);
    EXPECT_EQ(y(0, 0), 0.5f);
  }
}

TEST(PolicyPacMath, InvertingGradientsExactFormula) {
  nn::Matrix g(1, 4), p(1, 4);
  g << 2.0f, -2.0f, 1.0f, -1.0f;
  p << 1.0f, 1.0f, 4.0f, 0.0f;  // bounds [0, 4]
  invert_gradients(g, p, 0.0f, 4.0f);
  EXPECT_FLOAT_EQ(g(0, 0), 2.0f * (4 - 1) / 4);   // g > 0: (p_max - p) / range
  EXPECT_FLOAT_EQ(g(0, 1), -2.0f * (1 - 0) / 4);  // g < 0: (p - p_min) / range
  EXPECT_FLOAT_EQ(g(0, 2), 0.0f);                 // at p_max an increase is stopped
  EXPECT_FLOAT_EQ(g(0, 3), 0.0f);                 // at p_min a decrease is stopped
  nn::Matrix beyond(1, 1), at(1, 1);
  beyond << 1.0f;
  at << 5.0f;  // outside the bounds the push reverses
  invert_gradients(beyond, at, 0.0f, 4.0f);
  EXPECT_FLOAT_EQ(beyond(0, 0), -0.25f);
}

// dQ_k / dx for every k at a random state, on the policy's own critic.
std::vector<nn::Matrix> jacobian_rows(PacPolicy& policy) {
  nn::Tape tape;
  nn::Matrix s(1, 1), x(1, 2);
  s << 0.4f;
  x << 0.3f, -0.6f;
  const nn::Var xv = tape.variable(x);
  const nn::Var q = policy.hybrid().q_values(policy.critic(), tape.input(s), xv);
  std::vector<nn::Matrix> rows;
  for (int k = 0; k < 2; ++k) {
    nn::Matrix seed = nn::Matrix::Zero(1, 2);
    seed(0, k) = 1;
    tape.backward(q, seed);
    rows.emplace_back(xv.grad());
  }
  return rows;
}

TEST(PolicyPacMath, MultiPassHasZeroCouplingPdqnDoesNot) {
  const PolicySetup setup = tiny_setup();
  auto mp = make_pac("{critic: {hidden: [16, 16]}}", setup);
  const auto j = jacobian_rows(*mp);
  EXPECT_EQ(j[0](0, 1), 0.0f);  // dQ_0/dx_1
  EXPECT_EQ(j[1](0, 0), 0.0f);  // dQ_1/dx_0
  EXPECT_NE(j[0](0, 0), 0.0f);
  EXPECT_NE(j[1](0, 1), 0.0f);
  auto pdqn = make_pac("{architecture: pdqn, critic: {hidden: [16, 16]}}", setup);
  const auto jp = jacobian_rows(*pdqn);
  EXPECT_NE(jp[0](0, 1), 0.0f);
  EXPECT_NE(jp[1](0, 0), 0.0f);
}

std::string bytes_of(const nn::ParameterList<float>& list, bool grads) {
  std::string out;
  for (const nn::Parameter* p : list) {
    const nn::Matrix& m = grads ? p->grad : p->value;
    out.append(reinterpret_cast<const char*>(m.data()), m.size() * sizeof(float));
  }
  return out;
}

double total_q(PacPolicy& policy, const nn::Matrix& states) {
  nn::Tape tape;
  const nn::Var s = tape.input(states);
  const nn::Var q = policy.hybrid().q_values(policy.critic(), s, policy.actor().forward(s));
  return q.value().sum();
}

TEST(PolicyPacMath, ActorStepRaisesQAndLeavesTheCriticBitUnchanged) {
  for (const std::string bounds : {"tanh", "inverting_gradients"}) {
    auto policy = make_pac(
        "{bounds: " + bounds + ", actor: {hidden: [16], lr: 0.001}, critic: {hidden: [16]}}",
        tiny_setup());
    rl::ReplayBatch batch = tiny_batch();
    batch.observation.resize(4, 1);
    batch.observation << -1.0f, -0.3f, 0.2f, 0.9f;
    const std::string critic_values = bytes_of(policy->critic().parameters(), false);
    const std::string critic_grads = bytes_of(policy->critic().parameters(), true);
    const std::string actor_values = bytes_of(policy->actor().parameters(), false);
    const double before = total_q(*policy, batch.observation);
    policy->actor_step(batch);
    const double after = total_q(*policy, batch.observation);
    EXPECT_GT(after, before) << bounds;
    EXPECT_EQ(bytes_of(policy->critic().parameters(), false), critic_values) << bounds;
    EXPECT_EQ(bytes_of(policy->critic().parameters(), true), critic_grads) << bounds;
    EXPECT_NE(bytes_of(policy->actor().parameters(), false), actor_values) << bounds;
    EXPECT_FALSE(policy->critic().frozen());  // the freeze ends with the step
  }
}

}  // namespace
}  // namespace mthrl::pac
