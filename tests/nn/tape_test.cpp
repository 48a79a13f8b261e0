// The tape's contract: which gradients exist, freezing, stop_gradient, seeds, buffer reuse and
// errors.

#include <gtest/gtest.h>

#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/ops.hpp"
#include "mthrl/rl/rng.hpp"
#include "random_matrix.hpp"

namespace mthrl::nn {
namespace {

Matrix filled(int rows, int cols, float value) { return Matrix::Constant(rows, cols, value); }

// An actor feeding a critic, as in the TD3 / P-AC actor update.
struct ActorCritic {
  rl::Rng rng{11};
  Mlp actor{MlpSpec{.widths = {3, 8, 2}, .output_activation = Activation::kTanh}, rng};
  Mlp critic{MlpSpec{.widths = {5, 8, 1}}, rng};
  Matrix states = testing::random_matrix(4, 3, rng);

  Var actor_loss(Tape& tape) {
    const Var s = tape.input(states);
    return -mean(critic.forward(concat_cols(s, actor.forward(s))));
  }
};

TEST(NnTape, FrozenCriticPassesGradientsButKeepsItsOwn) {
  ActorCritic reference;
  Tape tape;
  reference.actor.zero_grad();
  tape.backward(reference.actor_loss(tape));

  ActorCritic frozen;
  for (Parameter* p : frozen.critic.parameters()) p->grad.setConstant(7);  // a sentinel
  frozen.actor.zero_grad();
  {
    FrozenScope scope(frozen.critic);
    EXPECT_TRUE(frozen.critic.frozen());
    tape.clear();
    tape.backward(frozen.actor_loss(tape));
  }
  EXPECT_FALSE(frozen.critic.frozen());  // restored
  // The actor's gradients are exactly those of the unfrozen graph...
  for (std::size_t i = 0; i < frozen.actor.parameters().size(); ++i) {
    EXPECT_EQ(frozen.actor.parameters()[i]->grad, reference.actor.parameters()[i]->grad) << i;
    EXPECT_GT(frozen.actor.parameters()[i]->grad.norm(), 0) << i;
  }
  // ...and the critic accumulated nothing.
  for (Parameter* p : frozen.critic.parameters())
    EXPECT_EQ(p->grad, filled(p->grad.rows(), p->grad.cols(), 7));
}

TEST(NnTape, OptimiserLeavesFrozenParametersAndTheirMomentsAlone) {
  ActorCritic net;
  Adam adam(net.critic.parameters(), AdamOptions{});
  for (Parameter* p : net.critic.parameters()) p->grad.setOnes();
  adam.step();  // moments are now non-zero
  const Mlp before = net.critic;
  const Matrix moment = adam.first_moment(0);
  net.critic.set_frozen(true);
  adam.step();
  for (std::size_t i = 0; i < before.parameters().size(); ++i) {
    EXPECT_EQ(net.critic.parameters()[i]->value, before.parameters()[i]->value);
  }
  EXPECT_EQ(adam.first_moment(0), moment);
}

TEST(NnTape, StopGradientBlocksItsInput) {
  Tape tape;
  Parameter a("a", 2, 2);
  a.value.setConstant(3);
  const Var x = tape.param(a);
  // d/da of sum(a * stop(a)) is stop(a) = 3, not 2a = 6.
  tape.backward(sum(x * stop_gradient(x)));
  EXPECT_EQ(a.grad, filled(2, 2, 3));
}

TEST(NnTape, VariablesHaveReadableGradients) {
  Tape tape;
  const Var x = tape.variable(filled(2, 3, 2));
  const Var y = square(x);
  tape.backward(sum(y));
  EXPECT_EQ(x.grad(), filled(2, 3, 4));
  EXPECT_EQ(y.grad(), filled(2, 3, 1));
  const Var c = tape.input(filled(2, 3, 1));
  EXPECT_THROW(c.grad(), std::logic_error);
}

TEST(NnTape, FusedLinearKeepsNoOutputGradientButActivateDoes) {
  Tape tape;
  Parameter w("w", 2, 2);
  Parameter b("b", 1, 2);
  w.value << 1, -1, 2, 0.5f;
  const Var x = tape.input(filled(1, 2, 1));
  const Var fused = linear(x, tape.param(w), tape.param(b), Activation::kTanh);
  const Var split = activate(linear(x, tape.param(w), tape.param(b)), Activation::kTanh);
  tape.backward(sum(fused) + sum(split));
  EXPECT_THROW(fused.grad(), std::logic_error);
  EXPECT_EQ(split.grad(), filled(1, 2, 1));
  // Both paths gave the parameters the same gradient: w.grad = 2 x^T (1 - tanh(z)^2).
  const Matrix z = filled(1, 2, 1) * w.value;
  EXPECT_TRUE(w.grad.isApprox(2 * filled(2, 1, 1) * (1 - z.array().tanh().square()).matrix()));
}

TEST(NnTape, SeededBackwardFeedsAModifiedGradient) {
  // Inverting gradients: read dQ/da, change it, push it back into the actor's graph.
  Tape tape;
  Parameter w("w", 1, 2);
  w.value << 2, -1;
  const Var a = tape.param(w) * 3.0f;
  Matrix seed(1, 2);
  seed << 0.5f, -4;
  tape.backward(a, seed);
  Matrix expected(1, 2);
  expected << 1.5f, -12;
  EXPECT_EQ(w.grad, expected);
}

TEST(NnTape, ParameterGradientsAccumulateUntilZeroed) {
  Tape tape;
  Parameter w("w", 1, 1);
  w.value << 2;
  for (int i = 0; i < 3; ++i) {
    tape.clear();
    tape.backward(square(tape.param(w)));
  }
  EXPECT_EQ(w.grad(0, 0), 12);
  w.zero_grad();
  EXPECT_EQ(w.grad(0, 0), 0);
}

// The float layer gradients of a batch and widths past one SIMD tile (16 floats with AVX-512),
// on the GEMM paths, against the products written out: x^T dy, dy w^T and the column sums of dy.
TEST(NnTape, WideLinearGradientsAreTheLayerProducts) {
  rl::Rng rng(3);
  Parameter x("x", 37, 35);
  Parameter w("w", 35, 20);
  Parameter b("b", 1, 20);
  for (Parameter* p : {&x, &w, &b})
    p->value = testing::random_matrix<float>(p->value.rows(), p->value.cols(), rng);
  const Matrix seed = testing::random_matrix<float>(37, 20, rng);
  Tape tape;
  tape.backward(linear(tape.param(x), tape.param(w), tape.param(b)), seed);
  const Eigen::MatrixXd xd = x.value.cast<double>();
  const Eigen::MatrixXd wd = w.value.cast<double>();
  const Eigen::MatrixXd sd = seed.cast<double>();
  EXPECT_LT((w.grad.cast<double>() - xd.transpose() * sd).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((x.grad.cast<double>() - sd * wd.transpose()).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((b.grad.cast<double>() - sd.colwise().sum()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(NnTape, ReusesItsBuffersWhenTheGraphRepeats) {
  ActorCritic net;
  Tape tape;
  std::vector<const float*> first;
  for (int step = 0; step < 3; ++step) {
    tape.clear();
    const Var loss = net.actor_loss(tape);
    tape.backward(loss);
    std::vector<const float*> buffers;
    for (int id = 0; id < tape.size(); ++id) buffers.push_back(tape.node(id).value);
    for (int id = 0; id < tape.size(); ++id) buffers.push_back(tape.node(id).grad);
    if (step == 0) {
      first = buffers;
    } else {
      EXPECT_EQ(buffers, first) << "step " << step;
    }
  }
}

TEST(NnTape, ShapeErrorsNameTheOpAndTheShapes) {
  Tape tape;
  const Var a = tape.input(filled(4, 3, 1));
  const Var b = tape.input(filled(2, 3, 1));
  try {
    add(a, b);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "nn::add: right operand 2x3 does not broadcast to 4x3 (it may be RxC, 1xC, Rx1 "
                 "or 1x1)");
  }
  EXPECT_THROW(concat_cols(a, b), std::invalid_argument);
  EXPECT_THROW(slice_cols(a, 2, 2), std::invalid_argument);
  EXPECT_THROW(gather(a, Indices::Constant(4, 3)), std::invalid_argument);
  EXPECT_THROW(reshape(a, 5, 2), std::invalid_argument);
  EXPECT_THROW(tape.backward(a, filled(4, 3, 1)), std::logic_error);  // nothing to differentiate
  const Var v = tape.variable(filled(4, 3, 1));
  EXPECT_THROW(tape.backward(v), std::invalid_argument);  // not 1x1 and no seed
}

TEST(NnTape, StaleAndForeignVarsAreErrors) {
  Tape tape;
  Tape other;
  const Var a = tape.input(filled(1, 1, 1));
  const Var b = other.input(filled(1, 1, 1));
  EXPECT_THROW(add(a, b), std::logic_error);
  tape.clear();
  EXPECT_THROW(a.value(), std::logic_error);
  EXPECT_THROW(Var().value(), std::logic_error);
}

TEST(NnOps, ValuesOfTheForwardPass) {
  Tape tape;
  Matrix q(2, 3);
  q << 1, 5, 2, -1, -3, 0;
  const Var x = tape.input(q);
  Indices taken(2);
  taken << 2, 0;
  EXPECT_EQ(gather(x, taken).value(), (Matrix(2, 1) << 2, -1).finished());
  EXPECT_EQ(row_max(x).value(), (Matrix(2, 1) << 5, 0).finished());
  EXPECT_EQ(row_min(x).value(), (Matrix(2, 1) << 1, -3).finished());
  EXPECT_EQ(row_sum(x).value(), (Matrix(2, 1) << 8, -4).finished());
  EXPECT_EQ(sum(x).value()(0, 0), 4);
  Indices argmax;
  row_argmax<float>(q, argmax);
  EXPECT_EQ(argmax, (Indices(2) << 1, 2).finished());
  EXPECT_EQ(repeat_rows(slice_cols(x, 1, 1), 2).value(), (Matrix(4, 1) << 5, 5, -3, -3).finished());
  EXPECT_EQ(clamp(x, -1.0f, 2.0f).value(), (Matrix(2, 3) << 1, 2, 2, -1, -1, 0).finished());
  const Var p = tape.input((Matrix(1, 2) << 1, 4).finished());
  const Var t = tape.input((Matrix(1, 2) << 3, 4).finished());
  EXPECT_FLOAT_EQ(mse(p, t).value()(0, 0), 2);              // (4 + 0) / 2
  EXPECT_FLOAT_EQ(huber(p, t, 1.0f).value()(0, 0), 0.75f);  // (1 * (2 - 0.5) + 0) / 2
  // log N(0; 0, 1) = -log(sqrt(2 pi)) per column.
  const Var zero = tape.input(Matrix::Zero(1, 2));
  EXPECT_FLOAT_EQ(gaussian_log_prob(zero, zero, zero).value()(0, 0), -1.8378771f);
  EXPECT_FLOAT_EQ(tanh_log_det_jacobian(zero).value()(0, 0), 0);
  // log(1 - tanh(20)^2) = log(4) - 40 + O(e^-40), where the naive formula gives log(0).
  EXPECT_FLOAT_EQ(tanh_log_det_jacobian(tape.input(filled(1, 1, 20))).value()(0, 0), -38.613706f);
}

}  // namespace
}  // namespace mthrl::nn
