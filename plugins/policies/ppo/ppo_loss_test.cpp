#include "ppo_loss.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "mthrl/nn/ops.hpp"

namespace mthrl::ppo {
namespace {

// Four samples, clip 0.2, one per region of the objective:
//   0: rho = 1.5, A = +1: clipped (rho > 1.2 with A > 0)   -> gradient 0
//   1: rho = 0.5, A = -2: clipped (rho < 0.8 with A < 0)   -> gradient 0
//   2: rho = 1.1, A = +3: inside                           -> d/dlogp = -rho A / 4
//   3: rho = 0.5, A = +1: below the range but A > 0, the min keeps rho A -> -rho A / 4
TEST(PpoLoss, GradientIsZeroWhereTheClipBindsAndRhoAOtherwise) {
  const std::array<float, 4> rho = {1.5f, 0.5f, 1.1f, 0.5f}, adv = {1, -2, 3, 1};
  nn::Matrix log_prob(4, 1), old_log_prob = nn::Matrix::Zero(4, 1), advantage(4, 1);
  for (int i = 0; i < 4; ++i) {
    log_prob(i, 0) = std::log(rho[i]);
    advantage(i, 0) = adv[i];
  }
  nn::Tape tape;
  const nn::Var lp = tape.variable(log_prob);
  const nn::Var loss = clipped_surrogate(lp, tape.input(old_log_prob), tape.input(advantage), 0.2f);
  tape.backward(loss);
  // L = -(1.2 * 1 + 0.5 * -2 ... min(0.5 * -2, 0.8 * -2) = -1.6 ... ) / 4
  const double expected = -(1.2 * 1 + (-1.6) + 1.1 * 3 + 0.5 * 1) / 4;
  EXPECT_NEAR(loss.value()(0, 0), expected, 1e-6);
  const auto g = lp.grad();
  EXPECT_EQ(g(0, 0), 0.0f);
  EXPECT_EQ(g(1, 0), 0.0f);
  EXPECT_NEAR(g(2, 0), -1.1 * 3 / 4, 1e-6);
  EXPECT_NEAR(g(3, 0), -0.5 * 1 / 4, 1e-6);
}

}  // namespace
}  // namespace mthrl::ppo
