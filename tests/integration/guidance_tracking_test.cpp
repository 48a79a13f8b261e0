// The path-tracking helpers of mthrl/tracking: Stanley's conventions and a closed loop on
// highway-env's kinematic bicycle, and the scene adapters of the lane follower and IDM.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mthrl/driving/bicycle.hpp"
#include "mthrl/driving/scene_controllers.hpp"
#include "mthrl/driving/stanley.hpp"
#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/guidance/fast_atan.hpp"
#include "mthrl/guidance/incremental_update.hpp"
#include "mthrl/guidance/path_guidance.hpp"
#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::guidance {
namespace {

using driving::idm_ego_acceleration;
using driving::lane_following_steering;
using driving::stanley;
using driving::StanleyCommand;
using testing::StraightRoadScene;

std::vector<PathPoint> straight_line(double y, double heading = 0) {
  std::vector<PathPoint> points;
  for (int j = -2; j <= 10; ++j) {
    points.push_back({5.0 * j, y + 5.0 * j * std::tan(heading), heading, 20, 0});
  }
  return points;
}

// fast_atan.hpp's documented accuracy over its whole input range: a dense linear sweep of
// [-20, 20], a log sweep of 1e-300..1e300 of both signs, the reduction boundaries and infinities.
TEST(GuidanceFastAtan, MatchesStdAtanTo1e15) {
  double worst = 0, worst_relative = 0;
  auto check = [&](double x) {
    const double error = std::abs(fast_atan(x) - std::atan(x));
    worst = std::max(worst, error);
    if (x != 0 && std::abs(x) < 1e-3) {
      worst_relative = std::max(worst_relative, error / std::abs(std::atan(x)));
    }
  };
  for (int i = -2000000; i <= 2000000; ++i) check(i * 1e-5);
  for (int e = -300; e < 300; ++e) {
    for (int k = 0; k < 100; ++k) {
      const double x = std::pow(10.0, e + k / 100.0);
      check(x);
      check(-x);
    }
  }
  for (double x : {0.2679491924311228, 1.0, std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::denorm_min()}) {
    check(x);
    check(std::nextafter(x, 0.0));
    check(std::nextafter(x, std::numeric_limits<double>::infinity()));
    check(-x);
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
  EXPECT_LE(worst, 1e-15);
  EXPECT_LE(worst_relative, 1e-15);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(fast_atan(inf), std::atan(inf), 1e-15);
  EXPECT_NEAR(fast_atan(-inf), std::atan(-inf), 1e-15);
  EXPECT_TRUE(std::signbit(fast_atan(-0.0)));
  EXPECT_TRUE(std::isnan(fast_atan(std::numeric_limits<double>::quiet_NaN())));
}

TEST(GuidanceStanley, SteersTowardsThePathAndClips) {
  // Path 1 m to +y, parallel: cross-track term only, atan(0.5 * 1 / 20).
  StanleyCommand c = stanley(straight_line(1.0), 0.0, 20.0);
  EXPECT_NEAR(c.cross_track_error, 1.0, 1e-12);
  EXPECT_NEAR(c.steering, std::atan2(0.5, 20.0), 1e-12);
  // Path to -y and the ego heading towards +y: both terms turn it towards -y.
  c = stanley(straight_line(-0.5), 0.1, 20.0);
  EXPECT_NEAR(c.heading_error, -0.1, 1e-12);
  EXPECT_NEAR(c.steering, -0.1 + std::atan2(-0.25, 20.0), 1e-12);
  // Far off at low speed: clipped to pi/6, or to the configured limit.
  EXPECT_NEAR(stanley(straight_line(10.0), 0.0, 1.0).steering, std::numbers::pi / 6, 1e-12);
  EXPECT_NEAR(stanley(straight_line(-10.0), 0.0, 1.0, {0.5, 0.2}).steering, -0.2, 1e-12);
  EXPECT_EQ(stanley(straight_line(0.0), 0.0, 0.0).nearest, 2u);
  EXPECT_THROW(stanley(std::vector<PathPoint>{}, 0.0, 20.0), std::invalid_argument);
}

TEST(GuidanceStanley, TracksALaneChangeOnTheKinematicBicycle) {
  StraightRoadScene scene(3, 4.0);
  VehicleState& ego = scene.ego_state();
  ego.y = 4.0;
  ego.speed = 25.0;
  scene.refresh_lanes();
  const FrenetOrigin start = ego_origin(scene, ego.lane);
  const Quintic path = solve_quintic(target_conditions(0.0, 90.0, 4.0));
  MotionGuidance g;
  fill_path_guidance(path, start, 2, ego.speed, SamplingOptions{}, g);

  driving::BicycleState body{ego.x, ego.y, ego.heading, ego.speed};
  double worst = 0;
  const double dt = 1.0 / 15;  // highway-env's simulation frame
  for (int frame = 0; frame < 15 * 8; ++frame) {
    reexpress(g, ego_origin(scene, g.frame.lane));
    const StanleyCommand c = stanley(g, scene);
    driving::bicycle_step({}, {0.0, c.steering}, dt, &body);
    ego.x = body.x, ego.y = body.y, ego.heading = body.heading, ego.speed = body.speed;
    scene.set_time((frame + 1) * dt);
    scene.refresh_lanes();
    const double x = ego.x - start.s;
    const double reference = x < path.length ? path.y(x) : 4.0;
    worst = std::max(worst, std::abs(ego.y - 4.0 - reference));
  }
  RecordProperty("max_cross_track_error_m", std::to_string(worst));
  EXPECT_LT(worst, 0.15);
  EXPECT_EQ(scene.ego().lane, 2);
  EXPECT_NEAR(ego.y, 8.0, 0.05);
  EXPECT_NEAR(ego.heading, 0.0, 0.01);
}

TEST(GuidanceSceneControllers, IdmFollowsTheLeaderInTheEgoLane) {
  StraightRoadScene scene(2, 4.0);
  scene.ego_state().speed = 20.0;
  scene.refresh_lanes();
  // Free road at the target speed: no acceleration; target above the limit is clipped to it.
  EXPECT_NEAR(idm_ego_acceleration(scene, 20.0), 0.0, 1e-12);
  EXPECT_NEAR(idm_ego_acceleration(scene, 50.0), 3.0 * (1 - std::pow(20.0 / 30.0, 4)), 1e-12);
  // A slow leader 15 m ahead in the same lane: IDM brakes, clipped to -6.
  scene.add_vehicle({.id = 1, .x = 15.0, .y = 0.0, .speed = 10.0});
  EXPECT_EQ(idm_ego_acceleration(scene, 20.0), -6.0);
  // The same leader in the other lane does not count.
  StraightRoadScene other(2, 4.0);
  other.ego_state().speed = 20.0;
  other.add_vehicle({.id = 1, .x = 15.0, .y = 4.0, .speed = 10.0});
  other.refresh_lanes();
  EXPECT_NEAR(idm_ego_acceleration(other, 20.0), 0.0, 1e-12);
}

TEST(GuidanceSceneControllers, LaneFollowerSteersTowardsTheTargetLane) {
  StraightRoadScene scene(3, 4.0);
  scene.ego_state().y = 4.0;
  scene.ego_state().speed = 20.0;
  scene.refresh_lanes();
  EXPECT_NEAR(lane_following_steering(scene, 1), 0.0, 1e-12);
  EXPECT_GT(lane_following_steering(scene, 2), 0.0);
  EXPECT_LT(lane_following_steering(scene, 0), 0.0);
}

}  // namespace
}  // namespace mthrl::guidance
