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
  EXPECT_DOUBLE_EQ(shaping_reward({.guidance_tracking = 0.2}, &g, false), -0.1);
  EXPECT_DOUBLE_EQ(shaping_reward({.guidance_tracking = 0.2}, nullptr, false), 0.0);
  EXPECT_DOUBLE_EQ(shaping_reward({.guidance_tracking = 0.2, .violation = -40}, &g, true), -40.1);
  EXPECT_DOUBLE_EQ(shaping_reward({.violation = -40}, &g, false), 0.0);
  EXPECT_DOUBLE_EQ(shaping_reward({}, &g, true), 0.0);
  EXPECT_FALSE(Shaping{}.any());
  EXPECT_TRUE(Shaping{.violation = -1}.any());
}

}  // namespace
}  // namespace mthrl::runner
