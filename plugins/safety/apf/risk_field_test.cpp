#include "risk_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::apf {
namespace {

// A 3-lane road of 4 m lanes, the ego in lane 1 (y = 4) at x = 0 and 20 m/s.
testing::StraightRoadScene road() {
  testing::StraightRoadScene scene(3, 4.0);
  scene.ego_state() = {.id = 0, .x = 0, .y = 4, .speed = 20};
  scene.refresh_lanes();
  return scene;
}

void add(testing::StraightRoadScene& scene, int id, double x, double y, double speed,
         double acceleration = 0) {
  scene.add_vehicle({.id = id, .x = x, .y = y, .speed = speed, .acceleration = acceleration});
  scene.refresh_lanes();
}

// A straight guidance along lane 1 from the ego: points at x = 10 j, times 0.5 j, j = 0..n-1.
MotionGuidance straight(int n, double frame_time = 0) {
  MotionGuidance g;
  g.frame = {.lane = 1, .s = 0, .r = 0, .time = frame_time};
  for (int j = 0; j < n; ++j) g.points.push_back({.x = 10.0 * j, .time = 0.5 * j});
  return g;
}

double severity_of(const MotionGuidance& g, const DrivingScene& scene, const RiskOptions& o = {},
                   std::vector<double>* points = nullptr, int* worst = nullptr) {
  Neighbours n;
  gather_neighbours(scene, g.frame.lane, o, n);
  if (points != nullptr) points->assign(g.points.size(), -1.0);
  return severity(g, n, o, points != nullptr ? std::span<double>(*points) : std::span<double>(),
                  worst);
}

TEST(ApfRisk, OneLeaderAtKnownOffsetsEqualsTheHandComputation) {
  auto scene = road();
  add(scene, 7, 20, 4.5, 15);  // 20 m ahead, 0.5 m to the side, 5 m/s slower, not braking
  std::vector<double> points;
  int worst = 0;
  const double k = severity_of(straight(3), scene, {}, &points, &worst);
  // X_s = (5 + 5)/2 + 20 * 1 + 5^2 / 6; Y_s = (2 + 2)/2; not closing: rho = 0.7 exp(-q / 2).
  const double xs = 5 + 20 + 25.0 / 6, ys = 2;
  auto rho = [&](double dx, double dy) {
    return 0.7 * std::exp(-0.5 * (dx * dx / (xs * xs) + dy * dy / (ys * ys)));
  };
  // Point j at x = 10 (j - 1), time 0.5 (j - 1); the leader at 20 + 15 t, y offset 0.5.
  const double i1 = 1 - std::exp(0.2 * (1 - 3)), i2 = 1 - std::exp(0.2 * (2 - 3));
  const double p1 = i1 * rho(0 - 20, -0.5), p2 = i2 * rho(10 - 27.5, -0.5);
  EXPECT_NEAR(points[0], p1, 1e-15);
  EXPECT_NEAR(points[1], p2, 1e-15);
  EXPECT_EQ(points[2], 0.0);  // I_g = 0
  EXPECT_NEAR(k, (p1 + p2) / 3, 1e-15);
  EXPECT_EQ(worst, 7);
}

TEST(ApfRisk, AClosingNeighbourAddsW2) {
  auto calm = road(), braking = road(), behind = road();
  add(calm, 1, 20, 4, 15, 0.0);
  add(braking, 1, 20, 4, 15, -2.0);  // the leader brakes: the gap closes
  add(behind, 1, 20, 4, 15, +2.0);   // it speeds away: only w1
  const MotionGuidance g = straight(5);
  const double k_calm = severity_of(g, calm);
  EXPECT_GT(k_calm, 0.0);
  EXPECT_NEAR(severity_of(g, braking), k_calm / 0.7, 1e-14);
  EXPECT_NEAR(severity_of(g, behind), k_calm, 1e-15);
  // A follower that accelerates towards the ego closes the gap too.
  auto follower = road(), slowing = road();
  add(follower, 2, -15, 4, 22, +1.5);
  add(slowing, 2, -15, 4, 22, 0.0);
  EXPECT_NEAR(severity_of(g, follower), severity_of(g, slowing) / 0.7, 1e-14);
}

TEST(ApfRisk, TheLiteralReadingAddsW2ForAFarVehicleThatIsNotBraking) {
  auto scene = road();
  add(scene, 1, 300, 4, 20);  // 300 m ahead at the ego's speed: no physical risk
  const MotionGuidance g = straight(5);
  EXPECT_LT(severity_of(g, scene), 1e-20);
  RiskOptions literal;
  literal.acceleration_term = AccelerationTerm::kLiteral;
  // P_2 = (0, 0): exp(0) = 1 at every point, so K = w2 mean(I_j).
  double mean_importance = 0;
  for (int j = 1; j <= 5; ++j) mean_importance += (1 - std::exp(0.2 * (j - 5))) / 5;
  EXPECT_NEAR(severity_of(g, scene, literal), 0.3 * mean_importance, 1e-15);
  // A braking vehicle keeps its coordinates in P_2: the far one adds nothing then.
  auto braking = road();
  add(braking, 1, 300, 4, 20, -1.0);
  EXPECT_LT(severity_of(g, braking, literal), 1e-20);
}

TEST(ApfRisk, AbsentNeighboursContributeNothing) {
  auto empty = road();
  int worst = 3;
  EXPECT_EQ(severity_of(straight(21), empty, {}, nullptr, &worst), 0.0);
  EXPECT_EQ(worst, -1);
  // A vehicle two lanes away is none of the six neighbours.
  testing::StraightRoadScene wide(4, 4.0);
  wide.ego_state() = {.id = 0, .x = 0, .y = 4, .speed = 20};
  wide.add_vehicle({.id = 1, .x = 5, .y = 12, .speed = 20});
  wide.refresh_lanes();
  EXPECT_EQ(severity_of(straight(21), wide), 0.0);
}

TEST(ApfRisk, PointsMeetTheNeighbourAtTheirOwnTime) {
  // Only the first of two points has weight (I_2 = 0). A leader at 30 m doing 10 m/s seen by a
  // point due at t = 0.7 s gives the risk of a still leader at its predicted position.
  MotionGuidance g;
  g.frame = {.lane = 1, .s = 0, .r = 0, .time = 3.0};
  g.points = {{.x = 12, .time = 0.7}, {.x = 40, .time = 5}};
  auto moving = road();
  moving.set_time(3.0);
  add(moving, 1, 30, 4, 10);
  const VehicleState predicted = moving.predict(1, 0.7);
  // The same relative speed, so the same X_s: a point due now meets it there.
  MotionGuidance now = g;
  now.points[0].time = 0;
  auto placed = road();
  placed.set_time(3.0);
  add(placed, 1, predicted.x, predicted.y, 10);
  EXPECT_NEAR(severity_of(g, moving), severity_of(now, placed), 1e-15);
  EXPECT_GT(severity_of(g, moving), 0.0);
  // A guidance last updated 0.2 s before the scene's time: its points are 0.2 s closer.
  MotionGuidance older = g;
  older.frame.time = 2.8;
  older.points[0].time = 0.9;
  EXPECT_NEAR(severity_of(older, moving), severity_of(g, moving), 1e-15);
}

TEST(ApfRisk, TheWorstNeighbourIsTheOneWithTheLargestShare) {
  auto scene = road();
  add(scene, 4, 60, 4, 20);  // far ahead
  add(scene, 9, -8, 4, 22);  // close behind, faster
  int worst = 0;
  EXPECT_GT(severity_of(straight(21), scene, {}, nullptr, &worst), 0.0);
  EXPECT_EQ(worst, 9);
}

TEST(ApfRisk, KStaysBelowOneEvenOnTopOfAVehicle) {
  auto scene = road();
  for (int k = 0; k < 6; ++k) add(scene, k + 1, 0.5 * k, 4, 20, -3);
  const double k = severity_of(straight(21), scene);
  EXPECT_GT(k, 0.0);
  EXPECT_LT(k, 1.0);
}

TEST(ApfRisk, RefusesNeighboursOfAnotherLane) {
  auto scene = road();
  Neighbours n;
  gather_neighbours(scene, 0, {}, n);
  EXPECT_THROW(severity(straight(3), n, {}), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::apf
