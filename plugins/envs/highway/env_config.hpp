#pragma once
// The configuration keys of the `highway` env and their translation into simulator options.
// Every key is documented in README.md; impossible combinations (a density the spawn window
// cannot hold, a simulation frequency that is not a multiple of the policy frequency, ...) are
// reported as mthrl::ConfigError at the offending key.

#include <vector>

#include "highway_env_reward.hpp"
#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/settings.hpp"
#include "paper_observation.hpp"
#include "paper_reward.hpp"
#include "simulation.hpp"
#include "spawn.hpp"

namespace highway {

enum class Scenario { kPaper, kHighwayEnv };
enum class ObservationModel { kPaper, kKinematics };
enum class RewardModel { kPaper, kHighwayEnv };

struct HighwayConfig {
  Scenario scenario = Scenario::kPaper;
  bool parity = false;  // highway-env's quirks (see README)
  int lanes = 3;
  double lane_width = 4.0, road_length = 10000.0, speed_limit = 30.0;
  int simulation_frequency = 10, policy_frequency = 10;
  double duration = 100.0;
  bool terminate_off_road = true;
  double max_steering = 0.52359877559829882;  // pi/6 [rad]
  double max_acceleration = 3.0;              // [m/s^2]
  ObservationModel observation = ObservationModel::kPaper;
  PaperObservationParams paper_observation;
  RewardModel reward = RewardModel::kPaper;
  PaperRewardParams paper_reward;
  HighwayEnvRewardParams highway_env_reward;
  PaperTraffic paper_traffic;
  HighwayEnvTraffic highway_env_traffic;
  EgoModel ego;
};

// The declared keys, in the order `mthrl plugins highway` lists them.
std::vector<mthrl::KeySpec> highway_keys();

// Reads validated settings; throws mthrl::ConfigError for impossible combinations.
HighwayConfig read_highway_config(const mthrl::Settings& settings);

}  // namespace highway
