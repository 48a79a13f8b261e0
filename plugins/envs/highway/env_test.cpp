// The Env: configuration errors, seeding, action validation, the paper scenario, observation,
// reward and scene queries.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "env_config.hpp"
#include "environment.hpp"
#include "highway_scene.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/driving/paper_observation.hpp"
#include "mthrl/driving/paper_reward.hpp"
#include "test_scenes.hpp"

namespace highway {
namespace {

using testing::highway_config;
using testing::on_lane;
using testing::three_lanes;
using namespace mthrl::driving;  // the paper observation and reward

std::string config_error(const std::string& yaml) {
  try {
    highway_config(yaml);
  } catch (const mthrl::ConfigError& e) {
    return e.what();
  }
  return "";
}

// --- Configuration ----------------------------------------------------------------------------

TEST(HighwayConfig, RejectsImpossibleSettings) {
  EXPECT_NE(config_error("lanes: 0").find("env.lanes"), std::string::npos);
  EXPECT_NE(config_error("speed_limit: 0").find("env.speed_limit"), std::string::npos);
  EXPECT_NE(config_error("paper: {vc_ratio: 20}").find("env.paper.vc_ratio"), std::string::npos);
  // A density too large to count is refused too, not spawned as an empty road.
  EXPECT_NE(config_error("paper: {vc_ratio: .inf}").find("env.paper.vc_ratio"), std::string::npos);
  EXPECT_NE(config_error("paper: {capacity: 1e300}").find("env.paper.vc_ratio"), std::string::npos);
  EXPECT_NE(config_error("simulation_frequency: 15").find("env.simulation_frequency"),
            std::string::npos);
  EXPECT_NE(config_error("paper: {speed_range: [25, 15]}").find("env.paper.speed_range"),
            std::string::npos);
  EXPECT_NE(config_error("highway_env: {initial_lane: 3}").find("env.highway_env.initial_lane"),
            std::string::npos);
  EXPECT_EQ(config_error(""), "");
}

TEST(HighwayConfig, ParitySwitchFollowsScenario) {
  EXPECT_FALSE(highway_config("").parity_on());
  EXPECT_TRUE(highway_config("scenario: highway_env").parity_on());
  EXPECT_FALSE(highway_config("scenario: highway_env\nparity: off").parity_on());
  const HighwayConfig paper = highway_config("");
  EXPECT_TRUE(paper.ego.has_target_speed);
  EXPECT_EQ(paper.ego.target_speed, 18.0);
  EXPECT_FALSE(paper.ego.clip_persists);
}

// --- Seeding and actions ----------------------------------------------------------------------

// 50 steps of a fixed action script: every observation and reward.
std::vector<double> run_steps(HighwayEnvironment& env) {
  std::vector<double> trace;
  std::vector<double> obs(env.spec().observation_size);
  for (int k = 0; k < 50; ++k) {
    const double action[2] = {0.01 * std::sin(k), 0.5};
    const mthrl::StepResult r = env.step(action);
    env.observe(obs);
    trace.insert(trace.end(), obs.begin(), obs.end());
    trace.push_back(r.reward);
  }
  return trace;
}

std::vector<double> rollout(HighwayEnvironment& env, std::uint64_t seed) {
  env.reset(seed);
  return run_steps(env);
}

TEST(HighwayEnv, SameSeedSameEpisode) {
  for (const char* yaml : {"", "scenario: highway_env"}) {
    HighwayEnvironment env(highway_config(yaml));
    const std::vector<double> a = rollout(env, 11);
    const std::vector<double> b = rollout(env, 12);
    const std::vector<double> c = rollout(env, 11);
    EXPECT_EQ(a, c) << yaml;
    EXPECT_NE(a, b) << yaml;
  }
}

// reset_to(the vehicles reset(seed) spawned) replays the episode of reset(seed).
TEST(HighwayEnv, ResetToGivenVehiclesIsResetFromThem) {
  for (const char* yaml : {"", "scenario: highway_env"}) {
    HighwayEnvironment env(highway_config(yaml));
    env.reset(5);
    const std::vector<Vehicle> spawned(env.simulation().vehicles().begin(),
                                       env.simulation().vehicles().end());
    const std::vector<double> expected = rollout(env, 5);
    env.reset_to(spawned);
    EXPECT_EQ(env.scene().time(), 0.0) << yaml;
    EXPECT_EQ(run_steps(env), expected) << yaml;
  }
  HighwayEnvironment env(highway_config(""));
  EXPECT_THROW(env.reset_to({}), std::invalid_argument);
}

TEST(HighwayEnv, RejectsNonFiniteActionsWithoutSideEffects) {
  HighwayEnvironment env(highway_config(""));
  env.step(std::vector<double>{0.0, 1.0});
  const std::vector<Vehicle> before(env.simulation().vehicles().begin(),
                                    env.simulation().vehicles().end());
  const double time = env.scene().time();
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(env.step(std::vector<double>{bad, 0.0}), std::invalid_argument);
    EXPECT_THROW(env.step(std::vector<double>{0.0, -bad}), std::invalid_argument);
  }
  EXPECT_THROW(env.step(std::vector<double>{0.0}), std::invalid_argument);
  EXPECT_EQ(env.scene().time(), time);
  ASSERT_EQ(env.simulation().vehicles().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(env.simulation().vehicles()[i].x, before[i].x);
    EXPECT_EQ(env.simulation().vehicles()[i].speed, before[i].speed);
  }
}

TEST(HighwayEnv, TruncatesAtDurationAndClipsActions) {
  HighwayEnvironment env(highway_config("duration: 1\npaper: {vc_ratio: 0.01}"));
  mthrl::StepResult r;
  for (int k = 0; k < 10; ++k) r = env.step(std::vector<double>{0.0, 100.0});
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.elapsed_steps, 10);
  EXPECT_EQ(env.simulation().vehicle(0).applied.acceleration, 3.0);
}

// --- Paper scenario ---------------------------------------------------------------------------

TEST(HighwayPaperScenario, TrafficAheadAndBehindAtTheConfiguredDensity) {
  HighwayEnvironment env(highway_config(""));
  int behind = 0, ahead = 0;
  std::vector<int> ego_lanes(3, 0);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed);
    const auto vehicles = env.simulation().vehicles();
    ASSERT_EQ(vehicles.size(), 21u);  // 0.3 * 2000 / 3600 / 20 * 800 * 3 = 20 + the ego
    const Vehicle& ego = vehicles[0];
    ++ego_lanes[static_cast<std::size_t>(ego.lane)];
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      const Vehicle& v = vehicles[i];
      EXPECT_GE(v.speed, 15.0);
      EXPECT_LT(v.speed, 25.0);
      if (i > 0) (v.x < ego.x ? behind : ahead) += 1;
      for (std::size_t j = i + 1; j < vehicles.size(); ++j) {
        if (vehicles[j].lane == v.lane) {
          EXPECT_GE(std::abs(vehicles[j].x - v.x), 15.0 - 1e-9);
        }
      }
    }
  }
  EXPECT_GT(behind, 50);
  EXPECT_GT(ahead, 50);
  for (int n : ego_lanes) EXPECT_GT(n, 0);
}

TEST(HighwayCreateRandom, SpawnsSingleFileAhead) {
  HighwayEnvironment env(
      highway_config("scenario: highway_env\nhighway_env: {others_check_collisions: false}"));
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    env.reset(seed);
    const auto vehicles = env.simulation().vehicles();
    ASSERT_EQ(vehicles.size(), 21u);
    EXPECT_EQ(vehicles[0].speed, 25.0);
    EXPECT_FALSE(vehicles[0].is_idm());
    EXPECT_FALSE(vehicles[0].has_target_speed);  // parity: the quirk is on
    EXPECT_TRUE(vehicles[0].check_collisions);
    for (std::size_t i = 1; i < vehicles.size(); ++i) {
      const Vehicle& v = vehicles[i];
      EXPECT_GT(v.x, vehicles[i - 1].x);  // each ahead of the farthest so far
      EXPECT_GE(v.speed, 21.0);
      EXPECT_LT(v.speed, 24.0);
      EXPECT_EQ(v.target_speed, v.speed);
      EXPECT_GE(v.delta, 3.5);
      EXPECT_LT(v.delta, 4.5);
      EXPECT_GE(v.timer, 0.0);
      EXPECT_LT(v.timer, 1.0);
      EXPECT_FALSE(v.check_collisions);
    }
  }
}

// --- Observation and reward -------------------------------------------------------------------

TEST(HighwayPaperObservation, SlotsRangeAndNormalisation) {
  const Road road = three_lanes();
  Simulation sim(road, SimulationParams{});
  sim.reset({on_lane(road, 1, 500, 20, false),   // ego, lane 1
             on_lane(road, 1, 540, 25, true),    // front, same lane
             on_lane(road, 0, 330, 20, true),    // rear left, but 170 m behind: absent
             on_lane(road, 2, 421, 18, true),    // rear right, 79 m behind
             on_lane(road, 0, 660, 30, true)});  // front left, exactly 160 m ahead
  HighwayScene scene(sim);
  scene.refresh(0);
  const PaperObservation o = paper_observation(scene, {});
  EXPECT_EQ(o[0], 1);
  EXPECT_EQ(o[1], 500);
  EXPECT_EQ(o[2], 4);
  auto slot = [&](int k) { return &o[static_cast<std::size_t>(6 + 6 * k)]; };
  EXPECT_EQ(slot(0)[0], 1);  // front, same lane
  EXPECT_EQ(slot(0)[1], 40);
  EXPECT_EQ(slot(0)[4], 5);
  EXPECT_EQ(slot(1)[0], 0);  // no rear in lane 1
  EXPECT_EQ(slot(2)[0], 1);  // front left
  EXPECT_EQ(slot(2)[1], 160);
  EXPECT_EQ(slot(2)[2], -4);
  EXPECT_EQ(slot(3)[0], 0);  // rear left out of range
  EXPECT_EQ(slot(4)[0], 0);  // no front right
  EXPECT_EQ(slot(5)[0], 1);  // rear right
  EXPECT_EQ(slot(5)[1], -79);
  std::vector<float> n(kPaperObservationSize);
  normalise_paper_observation(o, scene, road.lane(0).length(), {}, n);
  for (float v : n) {
    EXPECT_GE(v, -1.0f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_FLOAT_EQ(n[0], 0.0f);
  EXPECT_FLOAT_EQ(n[6 + 1], 0.25f);
}

TEST(HighwayPaperReward, Equation19Terms) {
  PaperRewardInput in;
  in.speed = 18;
  EXPECT_DOUBLE_EQ(paper_reward({}, in), 1.0);
  in.speed = 0;  // 1 - 1 - 1
  EXPECT_DOUBLE_EQ(paper_reward({}, in), -1.0);
  in.speed = 18;
  in.violation = true;
  in.steering = 0.1;
  in.last_steering = -0.1;
  in.acceleration = -2;
  in.last_acceleration = 1;
  EXPECT_DOUBLE_EQ(paper_reward({}, in), -10 + 1 - (0.5 * 0.1 + 0.2 * 0.2) - (0.5 * 2 + 0.2 * 3));
}

// --- Scene queries ----------------------------------------------------------------------------

TEST(HighwayScene, NeighboursTtcPredictionAndViolation) {
  const Road road = three_lanes();
  Simulation sim(road, SimulationParams{});
  Vehicle ego = on_lane(road, 1, 100, 20, false);
  ego.y += 0.5;
  ego.update_direction();
  sim.reset({ego, on_lane(road, 1, 130, 15, true), on_lane(road, 2, 90, 25, true)});
  HighwayScene scene(sim);
  scene.refresh(0);
  EXPECT_EQ(scene.lane_count(), 3);
  EXPECT_DOUBLE_EQ(scene.ego_centre_offset(), 0.5);
  EXPECT_DOUBLE_EQ(scene.to_frenet(2, 10, 7).r, -1);
  EXPECT_EQ(scene.neighbour(1, mthrl::Side::kFront)->id, 1);
  EXPECT_FALSE(scene.neighbour(1, mthrl::Side::kRear).has_value());
  EXPECT_EQ(scene.neighbour(2, mthrl::Side::kRear)->id, 2);
  EXPECT_FALSE(scene.neighbour(5, mthrl::Side::kFront).has_value());
  EXPECT_DOUBLE_EQ(scene.ttc_to_leader(1, 10), (30.0 - 5.0) / 5.0);
  EXPECT_DOUBLE_EQ(scene.ttc_to_leader(2, 10), 10);
  const mthrl::VehicleState p = scene.predict(2, 2.0);
  EXPECT_DOUBLE_EQ(p.x, 140);
  EXPECT_EQ(p.lane, 2);
  EXPECT_FALSE(scene.violation().any());
  EXPECT_THROW(scene.lane_width(3), std::out_of_range);
}

}  // namespace
}  // namespace highway
