#include <gtest/gtest.h>

#include <memory>

#include "discrete_guidance.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::discrete {
namespace {

// Lateral options and, with speed options, option = lateral * 3 + speed.
constexpr int kLeft = 0, kKeep = 1, kRight = 2;
constexpr int kSlower = 0, kSame = 1, kFaster = 2;

std::unique_ptr<Guidance> make(const std::string& yaml = "{}") {
  std::unique_ptr<PluginObject> object = describe().create(make_settings(describe(), yaml));
  return std::unique_ptr<Guidance>(dynamic_cast<Guidance*>(object.release()));
}

testing::StraightRoadScene scene_at(double y, double speed) {
  testing::StraightRoadScene scene(3, 4.0);
  scene.ego_state().x = 10;
  scene.ego_state().y = y;
  scene.ego_state().speed = speed;
  scene.refresh_lanes();
  return scene;
}

TEST(GuidanceDiscrete, DeclaresThreeOrNineParameterlessOptions) {
  const HighActionSpace lanes = make()->action_space(scene_at(4, 25));
  ASSERT_EQ(lanes.options.size(), 3u);
  EXPECT_EQ(lanes.options[kLeft].name, "left");
  EXPECT_EQ(lanes.options[kRight].name, "right");
  EXPECT_TRUE(lanes.options[kKeep].params.low.empty());
  const HighActionSpace both = make("{speed_options: true}")->action_space(scene_at(4, 25));
  ASSERT_EQ(both.options.size(), 9u);
  EXPECT_EQ(both.options[kRight * 3 + kFaster].name, "right/faster");
  EXPECT_EQ(make("{speed_options: true}")->encoding_size(), 9u + 3u + 63u);
}

TEST(GuidanceDiscrete, LaneChangeHasAFixedShapeScaledBySpeed) {
  const auto g = make();
  for (double v : {10.0, 25.0}) {
    const MotionGuidance m = g->build({kRight, {}}, scene_at(4.3, v));
    EXPECT_EQ(m.target_lane, 2);
    EXPECT_NEAR(m.target.x, 3.0 * v, 1e-9);
    EXPECT_NEAR(m.target.y, 3.7, 1e-9);
    // Same shape: half way along, y is half the offset (the quintic is odd about its middle).
    const guidance::Quintic shape = guidance::solve_quintic({3.0 * v, {}, {3.7, 0, 0}});
    for (const PathPoint& p : m.points) {
      EXPECT_NEAR(p.y, shape.y(std::min(p.x, 3.0 * v)), 1e-9);
      EXPECT_EQ(p.speed, v < 22.5 ? 20.0 : 25.0);
    }
  }
  const MotionGuidance keep = g->build({kKeep, {}}, scene_at(4.3, 25));
  EXPECT_NEAR(keep.target.y, -0.3, 1e-9);  // back to the centre
}

TEST(GuidanceDiscrete, TargetSpeedsStepAlongTheLadder) {
  const auto g = make("{speed_options: true}");
  const testing::StraightRoadScene scene = scene_at(4, 23);  // nearest level 25
  EXPECT_EQ(g->build({kKeep * 3 + kSlower, {}}, scene).target.speed, 20.0);
  EXPECT_EQ(g->build({kKeep * 3 + kSame, {}}, scene).target.speed, 25.0);
  EXPECT_EQ(g->build({kKeep * 3 + kFaster, {}}, scene).target.speed, 30.0);
  // At the top of the ladder faster means keep, and the recorded action says so.
  const MotionGuidance top = g->build({kLeft * 3 + kFaster, {}}, scene_at(4, 31));
  EXPECT_EQ(top.target.speed, 30.0);
  EXPECT_EQ(top.action.option, kLeft * 3 + kSame);
  EXPECT_EQ(make("{target_speeds: [15, 18]}")->build({kKeep, {}}, scene).target.speed, 18.0);
}

TEST(GuidanceDiscrete, EdgesAndBadInput) {
  const auto g = make();
  const MotionGuidance m = g->build({kRight, {}}, scene_at(8, 25));
  EXPECT_EQ(m.target_lane, 2);
  EXPECT_EQ(m.action.option, kKeep);
  EXPECT_THROW(g->build({3, {}}, scene_at(8, 25)), std::invalid_argument);
  EXPECT_THROW(g->build({-1, {}}, scene_at(8, 25)), std::invalid_argument);
  EXPECT_THROW(g->build({kKeep, {1.0}}, scene_at(8, 25)), std::invalid_argument);
  EXPECT_THROW(describe().create(make_settings(describe(), "{target_speeds: [30, 20]}")),
               ConfigError);
}

TEST(GuidanceDiscrete, RelabelsLaneAndSpeedOnceReached) {
  const auto g = make("{speed_options: true}");
  testing::StraightRoadScene scene = scene_at(4, 24);
  MotionGuidance m = g->build({kLeft * 3 + kFaster, {}}, scene);
  EXPECT_EQ(m.observed.option, kLeft * 3 + kFaster);
  // Half-way over, still in lane 1, and faster.
  scene.ego_state().x += 20;
  scene.ego_state().y = 2.2;
  scene.ego_state().speed = 27;
  scene.set_time(0.8);
  scene.refresh_lanes();
  g->update(m, scene);
  EXPECT_EQ(m.observed.option, kLeft * 3 + kFaster);
  // In lane 0 at 29 m/s: both goals reached.
  scene.ego_state().x += 10;
  scene.ego_state().y = 1.0;
  scene.ego_state().speed = 29;
  scene.refresh_lanes();
  g->update(m, scene);
  EXPECT_EQ(m.observed.option, kKeep * 3 + kSame);
  EXPECT_EQ(m.target.speed, 30.0);
  EXPECT_NEAR(m.target.y, -1.0, 1e-9);
}

}  // namespace
}  // namespace mthrl::discrete
