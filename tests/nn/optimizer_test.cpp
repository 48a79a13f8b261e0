// Optimisers, schedules, clipping and target updates against hand-computed values.

#include <gtest/gtest.h>

#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/grad_clip.hpp"
#include "mthrl/nn/sgd.hpp"
#include "mthrl/nn/target_update.hpp"

namespace mthrl::nn {
namespace {

using ParameterD = BasicParameter<double>;
using MatrixD = MatrixR<double>;

MatrixD row(double a, double b) { return (MatrixD(1, 2) << a, b).finished(); }

TEST(NnAdam, TwoStepsByHand) {
  ParameterD w("w", 1, 2);
  w.value = row(1.0, -2.0);
  BasicAdam<double> adam({&w}, AdamOptions{.lr = LrSchedule::constant(0.1)});
  // Step 1, g = (0.5, -1): m = 0.1 g, v = 0.001 g^2, so m^ = g and sqrt(v^) = |g|:
  // w -= 0.1 * g / (|g| + 1e-8).
  w.grad = row(0.5, -1.0);
  adam.step();
  EXPECT_NEAR(w.value(0), 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-15);
  EXPECT_NEAR(w.value(1), -2.0 + 0.1 * 1.0 / (1.0 + 1e-8), 1e-15);
  // Step 2, g = (-0.25, 3): for w0, m = 0.9 * 0.05 - 0.1 * 0.25 = 0.02,
  // v = 0.999 * 0.00025 + 0.001 * 0.0625 = 0.00031225, corrections 1 - 0.9^2 and 1 - 0.999^2.
  w.grad = row(-0.25, 3.0);
  adam.step();
  const double m0 = 0.02 / 0.19;
  const double v0 = 0.00031225 / 0.001999;
  EXPECT_NEAR(w.value(0), 0.900000002 - 0.1 * m0 / (std::sqrt(v0) + 1e-8), 1e-12);
  EXPECT_NEAR(w.value(0), 0.8733662987078463, 1e-12);
  EXPECT_NEAR(w.value(1), -1.9494189841087441, 1e-12);
  EXPECT_EQ(adam.steps(), 2);
  EXPECT_NEAR(adam.first_moment(0)(1), 0.21, 1e-15);
  EXPECT_NEAR(adam.second_moment(0)(1), 0.009999, 1e-15);
}

TEST(NnAdam, L2AndDecoupledWeightDecay) {
  // One step from w = 1, g = 0.5, lr 0.1, decay 0.1.
  ParameterD l2("w", 1, 1);
  l2.value(0) = 1;
  l2.grad(0) = 0.5;
  BasicAdam<double>({&l2}, {.lr = LrSchedule::constant(0.1), .weight_decay = 0.1}).step();
  // g = 0.5 + 0.1 * 1 = 0.6 and the first step moves by lr * g / (|g| + eps).
  EXPECT_NEAR(l2.value(0), 1 - 0.1 * 0.6 / (0.6 + 1e-8), 1e-15);

  ParameterD decoupled("w", 1, 1);
  decoupled.value(0) = 1;
  decoupled.grad(0) = 0.5;
  BasicAdam<double>(
      {&decoupled},
      {.lr = LrSchedule::constant(0.1), .weight_decay = 0.1, .decoupled_weight_decay = true})
      .step();
  // w = 1 * (1 - 0.1 * 0.1), then the plain step of 0.1 * 0.5 / (0.5 + eps).
  EXPECT_NEAR(decoupled.value(0), 0.99 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-15);
}

TEST(NnAdam, OptionsAreValidated) {
  std::string error;
  EXPECT_FALSE((AdamOptions{.beta2 = 1.0}.is_valid(&error)));
  EXPECT_EQ(error, "beta2 must be in [0, 1), got 1");
  EXPECT_FALSE((AdamOptions{.lr = LrSchedule::constant(0)}.is_valid(&error)));
  EXPECT_EQ(error, "lr: learning rate must be finite and > 0, got 0");
  EXPECT_THROW(Adam({}, AdamOptions{.eps = 0}), std::invalid_argument);
}

TEST(NnLrSchedule, ConstantAndLinearDecay) {
  const LrSchedule constant = LrSchedule::constant(3e-4);
  EXPECT_EQ(constant.at(0), 3e-4);
  EXPECT_EQ(constant.at(1'000'000), 3e-4);
  const LrSchedule linear = LrSchedule::linear(1e-4, 0.25e-4, 100);
  EXPECT_DOUBLE_EQ(linear.at(0), 1e-4);
  EXPECT_DOUBLE_EQ(linear.at(50), 0.625e-4);
  EXPECT_DOUBLE_EQ(linear.at(100), 0.25e-4);
  EXPECT_DOUBLE_EQ(linear.at(1000), 0.25e-4);
}

TEST(NnSgd, FollowsItsScheduleStepByStep) {
  ParameterD w("w", 1, 1);
  w.value(0) = 1;
  BasicSgd<double> sgd({&w}, {.lr = LrSchedule::linear(0.1, 0.0, 2), .weight_decay = 0.5});
  w.grad(0) = 2;
  EXPECT_DOUBLE_EQ(sgd.learning_rate(), 0.1);
  sgd.step();  // 1 - 0.1 * (2 + 0.5 * 1) = 0.75
  EXPECT_DOUBLE_EQ(w.value(0), 0.75);
  EXPECT_DOUBLE_EQ(sgd.learning_rate(), 0.05);
  sgd.step();  // 0.75 - 0.05 * (2 + 0.375) = 0.63125
  EXPECT_DOUBLE_EQ(w.value(0), 0.63125);
  sgd.step();  // rate 0 from here on
  EXPECT_DOUBLE_EQ(w.value(0), 0.63125);
  sgd.zero_grad();
  EXPECT_EQ(w.grad(0), 0);
}

TEST(NnGradClip, ScalesToTheGlobalNorm) {
  ParameterD a("a", 1, 1);
  ParameterD b("b", 1, 1);
  a.grad(0) = 3;
  b.grad(0) = 4;
  EXPECT_DOUBLE_EQ(clip_grad_norm<double>({&a, &b}, 10.0), 5);  // under the limit: untouched
  EXPECT_EQ(a.grad(0), 3);
  EXPECT_DOUBLE_EQ(clip_grad_norm<double>({&a, &b}, 1.0), 5);
  EXPECT_DOUBLE_EQ(a.grad(0), 3 / (5 + 1e-6));
  EXPECT_DOUBLE_EQ(b.grad(0), 4 / (5 + 1e-6));
  EXPECT_NEAR(grad_norm<double>({&a, &b}), 1, 1e-6);
}

TEST(NnTargetUpdate, PolyakAndHard) {
  ParameterD target("w", 1, 2);
  ParameterD source("w", 1, 2);
  target.value = row(1, -4);
  source.value = row(3, 4);
  polyak_update<double>({&target}, {&source}, 0.25);
  EXPECT_EQ(target.value, row(1.5, -2));  // 0.75 * 1 + 0.25 * 3, 0.75 * -4 + 0.25 * 4
  hard_update<double>({&target}, {&source});
  EXPECT_EQ(target.value, source.value);
  ParameterD other("bias", 2, 1);
  try {
    polyak_update<double>({&target}, {&other}, 0.5);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "nn::polyak_update: parameter 0 ('w') is 1x2 in the target, 2x1 in "
                 "the source");
  }
  EXPECT_THROW(polyak_update<double>({&target}, {&source}, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::nn
