#pragma once
// The configuration keys of the `highway` env, each bound to the field of HighwayConfig it sets.
// Every key is documented in README.md; impossible combinations (a density the spawn window
// cannot hold, a simulation frequency that is not a multiple of the policy frequency, ...) are
// reported as mthrl::ConfigError at the offending key.

#include <vector>

#include "highway_env_reward.hpp"
#include "mthrl/config/key_table.hpp"
#include "mthrl/driving/driving_env.hpp"
#include "mthrl/driving/paper_observation.hpp"
#include "mthrl/driving/paper_reward.hpp"
#include "simulation.hpp"
#include "spawn.hpp"

namespace highway {

enum class Scenario { kPaper, kHighwayEnv };
enum class ObservationModel { kPaper, kKinematics };
enum class RewardModel { kPaper, kHighwayEnv };
// highway-env's quirks (see README); kAuto: on for Scenario::kHighwayEnv, off for kPaper.
enum class Parity { kAuto, kOn, kOff };

struct HighwayConfig {
  Scenario scenario = Scenario::kPaper;
  Parity parity = Parity::kAuto;
  int lanes = 3;
  double lane_width = 4.0, road_length = 10000.0, speed_limit = 30.0;
  int simulation_frequency = 10, policy_frequency = 10;
  double duration = 100.0;
  bool terminate_off_road = true;
  mthrl::driving::ActionBox action;
  ObservationModel observation = ObservationModel::kPaper;
  mthrl::driving::PaperObservationParams paper_observation;
  RewardModel reward = RewardModel::kPaper;
  mthrl::driving::PaperRewardParams paper_reward;
  HighwayEnvRewardParams highway_env_reward;
  PaperTraffic paper_traffic;
  HighwayEnvTraffic highway_env_traffic;
  EgoModel ego;

  // Whether the quirks are on, `parity` resolved against the scenario.
  bool parity_on() const {
    return parity == Parity::kOn || (parity == Parity::kAuto && scenario == Scenario::kHighwayEnv);
  }
};

// The declared keys, in the order `mthrl plugins highway` lists them, and the rules on their
// combinations.
const mthrl::KeyTable<HighwayConfig>& highway_keys();

// Reads validated settings and sets what parity implies (the ego model); throws
// mthrl::ConfigError for impossible combinations.
HighwayConfig read_highway_config(const mthrl::Settings& settings);

}  // namespace highway
