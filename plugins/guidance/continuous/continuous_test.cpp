#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "continuous_guidance.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::continuous {
namespace {

std::unique_ptr<Guidance> make(const std::string& yaml = "{}") {
  std::unique_ptr<PluginObject> object = describe().create(make_settings(describe(), yaml));
  return std::unique_ptr<Guidance>(dynamic_cast<Guidance*>(object.release()));
}

testing::StraightRoadScene scene_at(double y, double speed, double heading = 0) {
  testing::StraightRoadScene scene(3, 4.0);
  scene.ego_state().x = 50;
  scene.ego_state().y = y;
  scene.ego_state().speed = speed;
  scene.ego_state().heading = heading;
  scene.refresh_lanes();
  return scene;
}

TEST(GuidanceContinuous, BoundsDependOnSpeedAndLanePosition) {
  const auto g = make();
  // Middle lane, 0.5 m right of the centre: y_g spans the neighbouring centres.
  for (double v : {0.0, 10.0, 25.0}) {
    const HighActionSpace space = g->action_space(scene_at(4.5, v));
    ASSERT_EQ(space.options.size(), 1u);
    const double low = std::max({5.0, 8.0, v * v / 7.4});
    EXPECT_NEAR(space.options[0].params.low[0], low, 1e-12);
    EXPECT_NEAR(space.options[0].params.high[0], std::max(low, 4 * v), 1e-12);
    EXPECT_NEAR(space.options[0].params.low[1], -4.5, 1e-12);
    EXPECT_NEAR(space.options[0].params.high[1], 3.5, 1e-12);
  }
  // Lane 0: nothing to the left.
  const HighActionSpace edge = g->action_space(scene_at(0.0, 20));
  EXPECT_NEAR(edge.options[0].params.low[1], 0.0, 1e-12);
  EXPECT_NEAR(edge.options[0].params.high[1], 4.0, 1e-12);
}

TEST(GuidanceContinuous, BuildsAQuinticToTheTargetPoint) {
  const auto g = make();
  const testing::StraightRoadScene scene = scene_at(4.0, 20, -0.03);
  const MotionGuidance m = g->build({0, {70.0, 2.5}}, scene);
  EXPECT_NEAR(m.target.x, 70.0, 1e-9);
  EXPECT_NEAR(m.target.y, 2.5, 1e-9);
  EXPECT_EQ(m.target_lane, 2);  // y = 6.5 lies in lane 2
  ASSERT_EQ(m.points.size(), 21u);
  EXPECT_NEAR(m.points[0].y, 0.0, 1e-12);
  EXPECT_NEAR(m.points[0].heading, -0.03, 1e-9);
  EXPECT_NEAR(m.points[14].x, 56.0, 1e-9);    // 0.2 s at 20 m/s
  EXPECT_NEAR(m.points.back().y, 2.5, 1e-9);  // past the target: along the lane at y_g
  const HighAction back = g->inverse(m, scene);
  EXPECT_EQ(back.option, 0);
  EXPECT_NEAR(back.params[0], 70.0, 1e-9);
  EXPECT_NEAR(back.params[1], 2.5, 1e-9);
}

TEST(GuidanceContinuous, ClampsTargetsAndRejectsNaN) {
  const auto g = make();
  const testing::StraightRoadScene scene = scene_at(4.0, 20);
  const MotionGuidance m = g->build({0, {1e4, -20.0}}, scene);
  EXPECT_NEAR(m.target.x, 80.0, 1e-9);
  EXPECT_NEAR(m.target.y, -4.0, 1e-9);
  EXPECT_EQ(m.target_lane, 0);
  EXPECT_THROW(g->build({0, {std::numeric_limits<double>::quiet_NaN(), 0.0}}, scene),
               std::invalid_argument);
  EXPECT_THROW(g->build({0, {60.0}}, scene), std::invalid_argument);
  EXPECT_THROW(g->build({1, {60.0, 0.0}}, scene), std::invalid_argument);
}

TEST(GuidanceContinuous, UpdateTracksTheRemainingTarget) {
  const auto g = make();
  testing::StraightRoadScene scene = scene_at(4.0, 20);
  MotionGuidance m = g->build({0, {70.0, 2.5}}, scene);
  double wx, wy;
  guidance::frame_to_world(scene, m.frame, m.target, &wx, &wy);
  scene.ego_state().x += 20;
  scene.ego_state().y += 0.4;
  scene.set_time(1.0);
  g->update(m, scene);
  double ux, uy;
  guidance::frame_to_world(scene, m.frame, m.target, &ux, &uy);
  EXPECT_NEAR(ux, wx, 1e-9);
  EXPECT_NEAR(uy, wy, 1e-9);
  EXPECT_NEAR(m.observed.params[0], 50.0, 1e-9);
  EXPECT_NEAR(m.observed.params[1], 2.1, 1e-9);
  std::vector<float> z(g->encoding_size());
  ASSERT_EQ(z.size(), 1u + 3u + 63u);
  g->encode(m, z);
  EXPECT_EQ(z[0], 1.0f);
  EXPECT_FLOAT_EQ(z[1], 0.5f);
}

}  // namespace
}  // namespace mthrl::continuous
