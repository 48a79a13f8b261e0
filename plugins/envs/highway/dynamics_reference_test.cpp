// The road-scenario and pure-kinematics fixtures of highway-env (reference README sections 1-2):
// IDM following, stopping, lane keeping from an offset, and the bicycle model with its speed clip.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "mthrl/driving/bicycle.hpp"
#include "reference_test_support.hpp"
#include "simulation.hpp"

namespace highway {
namespace {

using testing::expect_tables_near;
using testing::reference_file;

constexpr double kTolerance = 1e-9;
constexpr double kDt = 1.0 / 15;
constexpr int kSteps = 450;

std::string g17(double v) { return fmt::format("{:.17g}", v); }

// --- Pure kinematics -------------------------------------------------------------------------

struct KinematicCase {
  const char* file;
  double v0, steering, acceleration, dt;
  bool reapplied;
};

std::string run_kinematics(const KinematicCase& c) {
  const mthrl::driving::BicycleParams params;
  mthrl::driving::BicycleState state{0, 0, 0, c.v0};
  mthrl::driving::BicycleCommand command{c.acceleration, c.steering};
  std::string csv = "step,t,x,y,heading,speed,acc_applied,steer_applied\n";
  const int steps = static_cast<int>(std::lround(5.0 / c.dt));
  for (int k = 0; k <= steps; ++k) {
    csv += fmt::format("{},{},{},{},{},{},", k, g17(k * c.dt), g17(state.x), g17(state.y),
                       g17(state.heading), g17(state.speed));
    if (k == steps) {
      csv += ",\n";
      break;
    }
    if (c.reapplied) command = {c.acceleration, c.steering};
    mthrl::driving::clip_command(params, state.speed, false, &command);
    csv += fmt::format("{},{}\n", g17(command.acceleration), g17(command.steering));
    mthrl::driving::bicycle_step(params, command, c.dt, &state);
  }
  return csv;
}

class HighwayKinematicsReference : public ::testing::TestWithParam<KinematicCase> {};

TEST_P(HighwayKinematicsReference, MatchesHighwayEnv) {
  const KinematicCase& c = GetParam();
  const CsvTable actual = CsvTable::parse(run_kinematics(c), "kinematics");
  const CsvTable expected = CsvTable::read(reference_file(c.file));
  testing::print_errors(c.file,
                        expect_tables_near(expected, actual, expected.header(), kTolerance));
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, HighwayKinematicsReference,
    ::testing::Values(KinematicCase{"kin_const_steer_acc_dt15.csv", 10, 0.1, 1.0, 1.0 / 15, true},
                      KinematicCase{"kin_const_steer_acc_dt5.csv", 10, 0.1, 1.0, 1.0 / 5, true},
                      KinematicCase{"kin_max_speed_clip_dt15.csv", 39.9, 0.05, 5.0, 1.0 / 15, true},
                      KinematicCase{"kin_max_speed_clip_persist_dt15.csv", 39.9, 0.05, 5.0,
                                    1.0 / 15, false}));

// --- Road scenarios: 3 lanes, dt = 1/15 s, 30 s ---------------------------------------------

struct Spawn {
  const char* name;
  bool idm;
  double s, r, dheading, speed, target_speed;
};

Vehicle make_vehicle(const Road& road, const Spawn& spawn) {
  Vehicle v;
  road.lane(1).position(spawn.s, spawn.r, &v.x, &v.y);
  v.heading = road.lane(1).heading() + spawn.dheading;
  v.speed = spawn.speed;
  place_vehicle(road, &v);
  if (spawn.idm) {
    v.behaviour = Behaviour::kIdm;
    v.has_target_speed = true;
    v.target_speed = spawn.target_speed;
    v.enable_lane_change = false;
    v.timer = 0.5;
    v.delta = 4.0;
  }
  return v;
}

// Rows as in idm_*.csv: the state at step k and the command integrated over [k, k+1].
std::string run_road_scenario(const std::vector<Spawn>& spawns) {
  Simulation sim(Road(3, 4.0, 10000.0, 30.0), SimulationParams{});
  std::vector<Vehicle> vehicles;
  for (const Spawn& s : spawns) vehicles.push_back(make_vehicle(sim.road(), s));
  sim.reset(vehicles);
  std::vector<std::string> states;
  std::string csv =
      "step,t,vehicle,x,y,heading,speed,lane_id,target_lane_id,crashed,acc_cmd,steer_cmd\n";
  for (int k = 0; k <= kSteps; ++k) {
    states.clear();
    for (const Vehicle& v : sim.vehicles()) {
      states.push_back(
          fmt::format("{},{},{},{},{},{},{},", g17(v.x), g17(v.y), g17(v.heading), g17(v.speed),
                      v.lane, v.is_idm() ? std::to_string(v.target_lane) : "", v.crashed ? 1 : 0));
    }
    if (k < kSteps) sim.frame(kDt);
    for (std::size_t i = 0; i < spawns.size(); ++i) {
      const Vehicle& v = sim.vehicles()[i];
      const std::string command =
          k < kSteps ? fmt::format("{},{}", g17(v.applied.acceleration), g17(v.applied.steering))
                     : ",";
      csv += fmt::format("{},{},{},{}{}\n", k, g17(k * kDt), spawns[i].name, states[i], command);
    }
  }
  return csv;
}

void check_road_scenario(const std::string& file, const std::vector<Spawn>& spawns) {
  const CsvTable actual = CsvTable::parse(run_road_scenario(spawns), file);
  const CsvTable expected = CsvTable::read(reference_file(file));
  std::vector<std::string> columns = expected.header();
  std::erase(columns, "vehicle");
  testing::print_errors(file, expect_tables_near(expected, actual, columns, kTolerance));
  const std::size_t name = expected.column("vehicle");
  for (std::size_t r = 0; r < std::min(expected.rows(), actual.rows()); ++r) {
    ASSERT_EQ(expected.field(r, name), actual.field(r, name)) << "line " << expected.line(r);
  }
}

TEST(HighwayRoadScenario, IdmFollowsWithoutLaneChange) {
  check_road_scenario("idm_follow_nolc.csv",
                      {{"leader", false, 100, 0, 0, 20, 0}, {"follower", true, 50, 0, 0, 25, 30}});
}

TEST(HighwayRoadScenario, IdmStopsBehindStoppedVehicle) {
  check_road_scenario("idm_stop_behind_stopped.csv",
                      {{"stopped", false, 200, 0, 0, 0, 0}, {"follower", true, 0, 0, 0, 25, 25}});
}

TEST(HighwayRoadScenario, IdmKeepsLaneFromOffset) {
  check_road_scenario("idm_lane_keep_offset.csv", {{"ego", true, 0, 1.5, 0.05, 25, 25}});
}

}  // namespace
}  // namespace highway
