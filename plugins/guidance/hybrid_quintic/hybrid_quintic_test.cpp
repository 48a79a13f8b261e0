#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "hybrid_quintic_guidance.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::hybrid_quintic {
namespace {

constexpr int kLeft = 0, kKeep = 1, kRight = 2;

std::unique_ptr<Guidance> make(const std::string& yaml = "{}") {
  std::unique_ptr<PluginObject> object = describe().create(make_settings(describe(), yaml));
  return std::unique_ptr<Guidance>(dynamic_cast<Guidance*>(object.release()));
}

// Three 4 m lanes; the ego centred in the middle one.
testing::StraightRoadScene middle_lane_scene(double speed, double heading = 0) {
  testing::StraightRoadScene scene(3, 4.0);
  VehicleState& ego = scene.ego_state();
  ego.x = 100;
  ego.y = 4;
  ego.speed = speed;
  ego.heading = heading;
  scene.refresh_lanes();
  return scene;
}

// The prototype's bounds, written out independently of the library.
double expected_low(double offset, double v) {
  return std::max({5.0, std::sqrt(std::abs(20 * offset - offset * offset)), v * v / 7.4});
}

TEST(GuidanceHybridQuintic, BoundsFollowThePrototypeAsFunctionsOfSpeed) {
  const auto g = make();
  for (double v : {0.0, 3.0, 8.0, 15.0, 25.0, 35.0}) {
    const HighActionSpace space = g->action_space(middle_lane_scene(v));
    ASSERT_EQ(space.options.size(), 3u);
    EXPECT_EQ(space.options[kLeft].name, "left");
    for (int o : {kLeft, kRight}) {
      const double low = expected_low(4.0, v);
      EXPECT_NEAR(space.options[o].params.low[0], low, 1e-12) << "v " << v;
      EXPECT_NEAR(space.options[o].params.high[0], std::max(low, 4.0 * v), 1e-12) << "v " << v;
    }
    EXPECT_NEAR(space.options[kKeep].params.low[0], expected_low(0.0, v), 1e-12);
    EXPECT_NEAR(space.options[kKeep].params.high[0], expected_low(0.0, v), 1e-12);
  }
  // At 25 m/s: braking distance 84.5 m, lane change up to 100 m.
  const HighActionSpace fast = g->action_space(middle_lane_scene(25));
  EXPECT_NEAR(fast.options[kRight].params.low[0], 625 / 7.4, 1e-12);
  EXPECT_NEAR(fast.options[kRight].params.high[0], 100.0, 1e-12);
}

TEST(GuidanceHybridQuintic, BoundsFollowConfiguredValues) {
  const auto g = make("{bounds: {braking: 5.0, floor: 2.0}}");
  const HighActionSpace space = g->action_space(middle_lane_scene(20));
  EXPECT_NEAR(space.options[kKeep].params.low[0], 40.0, 1e-12);
}

TEST(GuidanceHybridQuintic, BuildsTheQuinticPathToTheTargetLaneCentre) {
  const auto g = make();
  const testing::StraightRoadScene scene = middle_lane_scene(25, 0.05);
  const MotionGuidance m = g->build({kRight, {90.0}}, scene);

  EXPECT_EQ(m.target_lane, 2);
  EXPECT_EQ(m.action.option, kRight);
  EXPECT_NEAR(m.action.params[0], 90.0, 1e-9);
  EXPECT_NEAR(m.target.x, 90.0, 1e-9);
  EXPECT_NEAR(m.target.y, 4.0, 1e-9);
  EXPECT_NEAR(m.target.heading, 0.0, 1e-9);
  ASSERT_EQ(m.points.size(), 21u);
  // Boundary conditions at the ego: position and heading.
  EXPECT_NEAR(m.points[0].x, 0.0, 1e-12);
  EXPECT_NEAR(m.points[0].y, 0.0, 1e-9);
  EXPECT_NEAR(m.points[0].heading, 0.05, 1e-9);
  for (std::size_t j = 0; j < m.points.size(); ++j) {
    const PathPoint& p = m.points[j];
    EXPECT_NEAR(p.x, 5.0 * j, 1e-9);  // 0.2 s at 25 m/s
    EXPECT_NEAR(p.time, 0.2 * j, 1e-12);
    EXPECT_EQ(p.speed, 25.0);
    if (p.x >= 90.0) {
      EXPECT_NEAR(p.y, 4.0, 1e-9);
      EXPECT_NEAR(p.heading, 0.0, 1e-9);
    }
  }
  EXPECT_GT(m.points[10].y, 0.5);
  EXPECT_LT(m.points[10].y, 3.5);
}

TEST(GuidanceHybridQuintic, ClampsDistanceAndRejectsNonFiniteInput) {
  const auto g = make();
  const testing::StraightRoadScene scene = middle_lane_scene(25);
  EXPECT_NEAR(g->build({kLeft, {1e6}}, scene).action.params[0], 100.0, 1e-9);
  EXPECT_NEAR(g->build({kLeft, {-3.0}}, scene).target.x, 625 / 7.4, 1e-9);
  EXPECT_THROW(g->build({kLeft, {std::numeric_limits<double>::quiet_NaN()}}, scene),
               std::invalid_argument);
  EXPECT_THROW(g->build({kLeft, {std::numeric_limits<double>::infinity()}}, scene),
               std::invalid_argument);
  EXPECT_THROW(g->build({3, {90.0}}, scene), std::invalid_argument);
  EXPECT_THROW(g->build({kLeft, {}}, scene), std::invalid_argument);
}

TEST(GuidanceHybridQuintic, ALaneBeyondTheRoadEdgeMeansKeep) {
  const auto g = make();
  testing::StraightRoadScene scene = middle_lane_scene(20);
  scene.ego_state().y = 0.5;
  scene.refresh_lanes();
  const HighActionSpace space = g->action_space(scene);
  EXPECT_EQ(space.options[kLeft].params.low, space.options[kKeep].params.low);
  const MotionGuidance m = g->build({kLeft, {60.0}}, scene);
  EXPECT_EQ(m.target_lane, 0);
  EXPECT_EQ(m.action.option, kKeep);
  EXPECT_NEAR(m.target.y, -0.5, 1e-9);  // back to the centre of lane 0
}

TEST(GuidanceHybridQuintic, InverseRecoversTheAction) {
  const auto g = make();
  const testing::StraightRoadScene scene = middle_lane_scene(22);
  for (int o : {kLeft, kKeep, kRight}) {
    const HighActionSpace space = g->action_space(scene);
    const double a = 0.5 * (space.options[o].params.low[0] + space.options[o].params.high[0]);
    const HighAction back = g->inverse(g->build({o, {a}}, scene), scene);
    EXPECT_EQ(back.option, o);
    EXPECT_NEAR(back.params[0], a, 1e-9);
  }
}

TEST(GuidanceHybridQuintic, SoftCurvatureBoundLengthensSlowLaneChanges) {
  // At 3 m/s x_min = 8 m, shorter than a quintic lane change with |kappa| <= 1/R0 needs.
  const testing::StraightRoadScene scene = middle_lane_scene(3);
  EXPECT_NEAR(make("{bvp: {curvature_weight: 0}}")->build({kRight, {8.0}}, scene).target.x, 8.0,
              1e-9);
  const MotionGuidance soft = make()->build({kRight, {8.0}}, scene);
  EXPECT_GT(soft.target.x, 9.0);
  EXPECT_EQ(soft.action.params[0], soft.target.x);
}

TEST(GuidanceHybridQuintic, UpdateKeepsWorldFixedPointsFixed) {
  const auto g = make();
  testing::StraightRoadScene scene = middle_lane_scene(25, 0.02);
  MotionGuidance m = g->build({kRight, {95.0}}, scene);
  std::vector<std::array<double, 2>> world;
  for (const PathPoint& p : m.points) {
    double x, y;
    guidance::frame_to_world(scene, m.frame, p, &x, &y);
    world.push_back({x, y});
  }

  // The ego drives 12.5 m and drifts 0.7 m in 0.5 s.
  scene.ego_state().x += 12.5;
  scene.ego_state().y += 0.7;
  scene.ego_state().heading = 0.06;
  scene.set_time(0.5);
  scene.refresh_lanes();
  g->update(m, scene);

  // Points 0..2 (x = 0, 5, 10 m) are behind the ego now and dropped.
  ASSERT_EQ(m.points.size(), 18u);
  for (std::size_t j = 0; j < m.points.size(); ++j) {
    double x, y;
    guidance::frame_to_world(scene, m.frame, m.points[j], &x, &y);
    EXPECT_NEAR(x, world[j + 3][0], 1e-9);
    EXPECT_NEAR(y, world[j + 3][1], 1e-9);
    EXPECT_NEAR(m.points[j].time, 0.2 * (j + 3) - 0.5, 1e-12);
  }
  EXPECT_NEAR(m.points[0].x, 2.5, 1e-9);
  EXPECT_NEAR(m.target.x, 95.0 - 12.5, 1e-9);
  EXPECT_NEAR(m.target.y, 4.0 - 0.7, 1e-9);
  EXPECT_EQ(m.observed.option, kRight);
  EXPECT_NEAR(m.observed.params[0], 82.5, 1e-9);
}

TEST(GuidanceHybridQuintic, ObservedOptionBecomesKeepOnceInTheTargetLane) {
  const auto g = make();
  testing::StraightRoadScene scene = middle_lane_scene(25);
  MotionGuidance m = g->build({kLeft, {90.0}}, scene);
  const FrenetOrigin start = m.frame;
  const guidance::Quintic path = guidance::solve_quintic({90.0, {}, {-4.0, 0, 0}});
  // Drive exactly along the path, 0.1 s at a time, and watch the label.
  bool crossed = false;
  for (int step = 1; step <= 20; ++step) {
    const double x = 2.5 * step;
    guidance::frame_to_world(scene, start, {x, path.y(x), 0, 0, 0}, &scene.ego_state().x,
                             &scene.ego_state().y);
    scene.set_time(0.1 * step);
    scene.refresh_lanes();
    g->update(m, scene);
    crossed = scene.ego().lane == 0;
    EXPECT_EQ(m.observed.option, crossed ? kKeep : kLeft) << "y " << scene.ego().y;
    EXPECT_EQ(m.action.option, kLeft);  // what was asked never changes
  }
  EXPECT_TRUE(crossed);
}

TEST(GuidanceHybridQuintic, EncodesAFixedSizeNormalisedVector) {
  const auto g = make();
  testing::StraightRoadScene scene = middle_lane_scene(25);
  MotionGuidance m = g->build({kRight, {90.0}}, scene);
  ASSERT_EQ(g->encoding_size(), 3u + 3u + 3u * 21u);
  std::vector<float> z(g->encoding_size());
  g->encode(m, z);
  EXPECT_EQ(z[0], 0.0f);
  EXPECT_EQ(z[1], 0.0f);
  EXPECT_EQ(z[2], 1.0f);
  EXPECT_FLOAT_EQ(z[3], 0.9f);  // target x 90 m / 100 m
  EXPECT_FLOAT_EQ(z[4], 0.5f);  // target y 4 m / 8 m
  for (float v : z) EXPECT_LE(std::abs(v), 1.0f);

  // After passing points the layout stays and the last point fills the tail.
  scene.ego_state().x += 30;
  scene.set_time(1.2);
  g->update(m, scene);
  std::vector<float> later(g->encoding_size());
  g->encode(m, later);
  const std::size_t last = later.size() - 3;
  EXPECT_EQ(later[last], later[last - 3]);
  EXPECT_EQ(later[last + 1], later[last - 2]);
  std::vector<float> wrong(5);
  EXPECT_THROW(g->encode(m, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::hybrid_quintic
