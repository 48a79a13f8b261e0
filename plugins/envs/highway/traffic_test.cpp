// Traffic model behaviour beyond the fixtures: the ego quirk, the neighbour tie rules against
// highway-env's scan, and the collision sweep against the all-pairs loop.

#include <gtest/gtest.h>

#include "mthrl/rl/rng.hpp"
#include "simulation.hpp"
#include "test_scenes.hpp"

namespace highway {
namespace {

using testing::on_lane;
using testing::three_lanes;

// Vehicle 1 (IDM, 25 m/s, wants 30) is stuck behind a 15 m/s leader in lane 0; lane 1 is free
// except for the plain ego 20 m behind it at 15 m/s. Returns whether vehicle 1 ever targets lane 1.
bool cuts_in_front_of_ego(bool ego_has_target_speed) {
  const Road road = three_lanes();
  Vehicle ego = on_lane(road, 1, 80, 15, false);
  ego.has_target_speed = ego_has_target_speed;
  ego.target_speed = 18;
  Vehicle idm = on_lane(road, 0, 100, 25, true);
  idm.target_speed = 30;
  idm.timer = 0.99;
  Vehicle leader = on_lane(road, 0, 130, 15, true);
  leader.enable_lane_change = false;
  Simulation sim(road, SimulationParams{});
  sim.reset({ego, idm, leader});
  for (int frame = 0; frame < 30; ++frame) {
    sim.vehicle(0).command = {};
    sim.frame(1.0 / 15);
    if (sim.vehicle(1).target_lane == 1) return true;
  }
  return false;
}

TEST(HighwayEgoQuirk, EgoWithoutTargetSpeedBlocksCutIn) {
  EXPECT_FALSE(cuts_in_front_of_ego(false));
}

TEST(HighwayEgoQuirk, EgoWithTargetSpeedAllowsCutIn) { EXPECT_TRUE(cuts_in_front_of_ego(true)); }

// Random scenes with equal s values and vehicles between lanes: the sorted index must give the
// same front/rear as highway-env's list-order scan for every vehicle, lane and point.
TEST(HighwayLaneOccupancy, SortedIndexMatchesListOrderScan) {
  const Road road = three_lanes();
  mthrl::rl::Rng random(42);
  for (int scene = 0; scene < 50; ++scene) {
    std::vector<Vehicle> vehicles;
    for (int i = 0; i < 40; ++i) {
      Vehicle v;
      v.x = 5.0 * random.uniform_int(20);  // many equal s
      v.y = random.uniform(-3, 11);        // some between lanes, some off the road
      place_vehicle(road, &v);
      vehicles.push_back(v);
    }
    LaneOccupancy occupancy;
    occupancy.rebuild(road, vehicles);
    for (int lane = 0; lane < 3; ++lane) {
      for (int self = -1; self < 40; ++self) {
        const double s = self >= 0 ? occupancy.local(lane, self).s : 5.0 * random.uniform_int(20);
        const Neighbours fast = occupancy.around_s(lane, s, self);
        const Neighbours scan = occupancy.around_s_by_scan(lane, s, self);
        ASSERT_EQ(fast.front, scan.front) << "scene " << scene << " lane " << lane;
        ASSERT_EQ(fast.rear, scan.rear) << "scene " << scene << " lane " << lane;
      }
    }
  }
}

// Dense, crash-prone traffic: the sweep and the all-pairs loop must give identical episodes.
TEST(HighwayCollisions, SweepMatchesAllPairs) {
  const Road road = three_lanes();
  mthrl::rl::Rng random(7);
  std::vector<Vehicle> vehicles;
  for (int i = 0; i < 60; ++i) {
    Vehicle v = on_lane(road, random.uniform_int(3), 8.0 * i + random.uniform(0, 3),
                        random.uniform(5, 35), i > 0);
    v.timer = random.uniform(0, 1);
    v.heading = random.uniform(-0.2, 0.2);
    v.update_direction();
    vehicles.push_back(v);
  }
  SimulationParams brute;
  brute.brute_force = true;
  Simulation fast(road, SimulationParams{}), slow(road, brute);
  fast.reset(vehicles);
  slow.reset(vehicles);
  int crashed = 0;
  for (int frame = 0; frame < 150; ++frame) {
    fast.frame(1.0 / 15);
    slow.frame(1.0 / 15);
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      const Vehicle& a = fast.vehicles()[i];
      const Vehicle& b = slow.vehicles()[i];
      ASSERT_EQ(a.x, b.x) << "frame " << frame << " vehicle " << i;
      ASSERT_EQ(a.y, b.y);
      ASSERT_EQ(a.heading, b.heading);
      ASSERT_EQ(a.speed, b.speed);
      ASSERT_EQ(a.crashed, b.crashed);
      ASSERT_EQ(a.target_lane, b.target_lane);
    }
  }
  for (const Vehicle& v : fast.vehicles()) crashed += v.crashed;
  EXPECT_GT(crashed, 0) << "the scene should exercise collisions";
}

TEST(HighwayCollisions, RearEndPredictsImpactAndCrashes) {
  const Road road = three_lanes();
  Vehicle a = on_lane(road, 1, 100, 30, false);
  Vehicle b = on_lane(road, 1, 105.5, 10, false);
  Simulation sim(road, SimulationParams{});
  sim.reset({a, b});
  sim.frame(0.2);  // a closes 4 m: now 1.5 m apart, overlapping
  EXPECT_TRUE(sim.vehicle(0).crashed);
  EXPECT_TRUE(sim.vehicle(1).crashed);
  EXPECT_TRUE(sim.vehicle(0).impact_pending);
}

}  // namespace
}  // namespace highway
