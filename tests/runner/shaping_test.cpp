// The terms of the shaping section (runner/shaping.hpp): guidance tracking, violation and the
// acceleration refund with its fade.

#include "mthrl/runner/shaping.hpp"

#include <gtest/gtest.h>

#include "mthrl/config/error.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/plugin.hpp"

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

TEST(Shaping, TheFadedRefundFallsLinearlyToZeroOverItsEpisodes) {
  const Shaping faded{.acceleration_refund = 0.4, .acceleration_refund_fade = 1000};
  EXPECT_DOUBLE_EQ(acceleration_refund_in(faded, 0), 0.4);
  EXPECT_DOUBLE_EQ(acceleration_refund_in(faded, 250), 0.3);
  EXPECT_DOUBLE_EQ(acceleration_refund_in(faded, 1000), 0.0);
  EXPECT_DOUBLE_EQ(acceleration_refund_in(faded, 5000), 0.0);  // never below 0
  EXPECT_DOUBLE_EQ(shaping_reward(faded, {.acceleration = -2, .training_episode = 500}), 0.4);
  // Unfaded, every episode earns the whole refund.
  EXPECT_DOUBLE_EQ(acceleration_refund_in({.acceleration_refund = 0.4}, 1'000'000), 0.4);
}

Shaping shaping_from(const std::string& yaml) {
  PluginDescriptor descriptor;
  descriptor.name = "shaping";
  descriptor.keys = shaping_keys();
  return read_shaping(make_settings(descriptor, yaml, "shaping", "s.yaml"));
}

TEST(Shaping, AFadeWithoutARefundIsAConfigErrorAtTheFade) {
  EXPECT_EQ(shaping_from("{acceleration_refund: 0.4, acceleration_refund_fade: 3000}")
                .acceleration_refund_fade,
            3000);
  try {
    shaping_from("{violation: -40, acceleration_refund_fade: 3000}");
    FAIL() << "a fade of no refund was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "shaping.acceleration_refund_fade");
    EXPECT_NE(std::string(e.what()).find("s.yaml:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("acceleration_refund is 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace mthrl::runner
