// The terms of the shaping section (runner/shaping.hpp): guidance tracking and violation.

#include "mthrl/runner/shaping.hpp"

#include <gtest/gtest.h>

#include "mthrl/guidance.hpp"

namespace mthrl::runner {
namespace {

MotionGuidance guidance_with(std::vector<PathPoint> points, double target_y) {
  MotionGuidance g;
  g.points = std::move(points);
  g.target.y = target_y;
  return g;
}

TEST(Shaping, TheTrackingErrorIsTheNextPointsLateralDistance) {
  EXPECT_DOUBLE_EQ(
      lateral_tracking_error(guidance_with({{.x = 1.5, .y = -0.75}, {.x = 3, .y = 2}}, 4)), 0.75);
  // Every point passed: the target is what is left to track.
  EXPECT_DOUBLE_EQ(lateral_tracking_error(guidance_with({}, -3.5)), 3.5);
}

TEST(Shaping, TheRewardIsMinusTheWeightTimesTheErrorPlusTheViolationTerm) {
  const MotionGuidance g = guidance_with({{.x = 2, .y = 0.5}}, 4);
  EXPECT_DOUBLE_EQ(shaping_reward({.guidance_tracking = 0.2}, {.guidance = &g}), -0.1);
  EXPECT_DOUBLE_EQ(shaping_reward({.guidance_tracking = 0.2}, {}), 0.0);
  EXPECT_DOUBLE_EQ(shaping_reward({.guidance_tracking = 0.2, .violation = -40},
                                  {.guidance = &g, .violation = true}),
                   -40.1);
  EXPECT_DOUBLE_EQ(shaping_reward({.violation = -40}, {.guidance = &g}), 0.0);
  EXPECT_DOUBLE_EQ(shaping_reward({}, {.guidance = &g, .violation = true, .acceleration = 2}), 0.0);
  EXPECT_FALSE(Shaping{}.any());
  EXPECT_TRUE(Shaping{.violation = -1}.any());
}

TEST(Shaping, TheAccelerationRefundPaysBackPerUnitOfAccelerationEitherWay) {
  const Shaping refund{.acceleration_refund = 0.4};
  EXPECT_TRUE(refund.any());
  EXPECT_DOUBLE_EQ(shaping_reward(refund, {.acceleration = -2.5}), 1.0);  // braking
  EXPECT_DOUBLE_EQ(shaping_reward(refund, {.acceleration = 0.5}), 0.2);
  EXPECT_DOUBLE_EQ(shaping_reward(refund, {.acceleration = 0}), 0.0);
}

}  // namespace
}  // namespace mthrl::runner
