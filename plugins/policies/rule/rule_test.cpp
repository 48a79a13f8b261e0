#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "mthrl/testing/straight_road_scene.hpp"
#include "rule_policy.hpp"
#include "support/policy_testing.hpp"

namespace mthrl::rule {
namespace {

constexpr double kMaxSteer = std::numbers::pi / 6;

std::unique_ptr<Policy> make(const std::string& yaml, double max_acceleration = 3.0) {
  PolicySetup setup;
  setup.observation_size = 42;
  setup.continuous = {{-kMaxSteer, -max_acceleration}, {kMaxSteer, max_acceleration}};
  return testing::policy_from_config<Policy>(describe(), yaml, setup);
}

// Ego in lane 1 (centre y = 4) of a 3-lane road, 0.5 m towards lane 2, heading 0.05 rad.
testing::StraightRoadScene scene_with_ego(double speed) {
  testing::StraightRoadScene scene(3, 4.0);
  scene.ego_state() = {.id = 0, .x = 10, .y = 4.5, .heading = 0.05, .speed = speed};
  scene.refresh_lanes();
  return scene;
}

PolicyOutput act(Policy& policy, const DrivingScene& scene, const MotionGuidance* guidance) {
  dynamic_cast<SceneConsumer&>(policy).bind_scene(&scene, guidance);
  PolicyOutput out;
  policy.act({}, ActMode::kGreedy, out);
  return out;
}

// Hand computations (highway-env's formulas, see README.md) in the comments.
TEST(PolicyRule, PidFollowsTheGuidanceLaneAndSpeed) {
  const auto scene = scene_with_ego(24);
  MotionGuidance g;
  g.target_lane = 2;
  g.target.speed = 25;
  const PolicyOutput out = act(*make("{}"), scene, &g);
  // r = 4.5 - 8 = -3.5; psi_c = asin(3.5/0.6/24); w = (psi_c - 0.05)/0.2;
  // beta = asin(2.5/24 w); delta = atan(2 tan beta).
  ASSERT_EQ(out.continuous.size(), 2u);
  EXPECT_NEAR(out.continuous[0], 0.20193494722126645, 1e-12);
  EXPECT_NEAR(out.continuous[1], (25.0 - 24.0) / 0.6, 1e-12);
  EXPECT_EQ(out.option, -1);
}

TEST(PolicyRule, PidWithoutGuidanceKeepsTheLaneAtTheTargetSpeedWithinBounds) {
  const auto scene = scene_with_ego(24);
  const PolicyOutput out = act(*make("{target_speed: 18}"), scene, nullptr);
  // r = 0.5 in lane 1; a = (18 - 24)/0.6 = -10, clipped to the action bound -3.
  EXPECT_NEAR(out.continuous[0], -0.088116878102405233, 1e-12);
  EXPECT_EQ(out.continuous[1], -3.0);
}

TEST(PolicyRule, IdmStanleyTracksThePathBehindTheLeader) {
  auto scene = scene_with_ego(20);
  scene.add_vehicle({.id = 1, .x = 60, .y = 4, .speed = 19});
  scene.refresh_lanes();
  MotionGuidance g;
  g.frame.lane = 1;
  g.points = {PathPoint{.x = 1, .y = -1, .heading = 0.1}, PathPoint{.x = 30, .y = -1}};
  const PolicyOutput out = act(*make("{controller: idm_stanley}", 6.0), scene, &g);
  // Stanley: nearest point (1, -1, 0.1), e = -sin 0.1 - cos 0.1, delta = 0.05 + atan2(0.5 e, 20).
  EXPECT_NEAR(out.continuous[0], 0.022635892528156253, 1e-12);
  // IDM: dv = (20 cos .05 - 19) cos .05 + 20 sin^2 .05, d* = 10 + 30 + 20 dv / (2 sqrt 15),
  // a = 3 (1 - (20/18)^4) - 3 (d*/50)^2.
  EXPECT_NEAR(out.continuous[1], -3.7546147822372351, 1e-12);
}

TEST(PolicyRule, IdmStanleyWithoutGuidanceTracksTheLaneCentre) {
  const auto scene = scene_with_ego(20);
  const PolicyOutput out = act(*make("{controller: idm_stanley}"), scene, nullptr);
  // Centreline 0.5 m to -y: delta = -0.05 + atan2(0.5 (-0.5), 20); free road above v* = 18:
  // a = 3 (1 - (20/18)^4) = -1.57...
  EXPECT_NEAR(out.continuous[0], -0.062499349019361682, 1e-12);
  EXPECT_NEAR(out.continuous[1], 3.0 * (1.0 - std::pow(20.0 / 18.0, 4)), 1e-12);
}

TEST(PolicyRule, SteeringIsClippedToTheActionBound) {
  auto scene = scene_with_ego(5);
  scene.ego_state().heading = -0.6;  // far off to the right at low speed
  const PolicyOutput out = act(*make("{}"), scene, nullptr);
  EXPECT_EQ(out.continuous[0], kMaxSteer);
}

TEST(PolicyRule, RefusesOtherSpacesAndUnboundUse) {
  const auto object = testing::policy_from_config<Policy>(describe(), "{}");
  Policy& policy = *object;
  PolicyOutput out;
  EXPECT_THROW(policy.act({}, ActMode::kGreedy, out), std::logic_error);
  PolicySetup discrete;
  discrete.options = 3;
  EXPECT_THROW(policy.setup(discrete), std::invalid_argument);
  PolicySetup control;
  control.continuous = {{-1, -1}, {1, 1}};
  policy.setup(control);
  EXPECT_THROW(policy.act({}, ActMode::kGreedy, out), std::logic_error);  // no scene bound
  EXPECT_FALSE(policy.learns());
}

}  // namespace
}  // namespace mthrl::rule
