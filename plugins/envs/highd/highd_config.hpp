#pragma once
// The configuration keys of the `highd` env, each bound to the field of HighdConfig it sets.
// Every key is documented in README.md. Reading the keys touches no file: the recordings are
// indexed when the env is made, so `mthrl validate` stays fast.

#include <string>

#include "mthrl/config/key_table.hpp"
#include "mthrl/driving/driving_env.hpp"
#include "mthrl/driving/idm.hpp"
#include "mthrl/driving/paper_observation.hpp"
#include "mthrl/driving/paper_reward.hpp"

namespace highd {

enum class EgoClass { kCar, kTruck, kAny };

struct HighdConfig {
  std::string path;   // directory of recordings (XX_tracks.csv, XX_tracksMeta.csv, ...)
  int recording = 0;  // recording id; 0 = sample among every recording of `path`
  int ego = -1;       // ego track id; -1 = sample one with the reset seed
  EgoClass ego_class = EgoClass::kCar;
  double min_traversal = 380;  // a sampled ego's traveledDistance at least [m]
  bool reactive = false;       // logged vehicles switch to IDM when the ego is within their gap
  mthrl::driving::IdmParams idm;
  int simulation_frequency = 10, policy_frequency = 10;
  double speed_limit = 30;  // of every lane when the recording has none (speedLimit -1) [m/s]
  double duration = 100;    // episode time limit [s]; the section usually ends it first
  bool terminate_off_road = true;
  mthrl::driving::ActionBox action;
  mthrl::driving::PaperObservationParams observation;
  // The x extent the normalised observation maps to [-1, 1]: the highway env's road_length, so
  // that a policy trained there sees positions on the scale it knows.
  double observation_road_length = 10000;
  mthrl::driving::PaperRewardParams reward;
  int cached_recordings = 4;  // recordings kept in memory at once
};

const mthrl::KeyTable<HighdConfig>& highd_keys();

// Reads validated settings; mthrl::ConfigError for an empty path or impossible frequencies.
HighdConfig read_highd_config(const mthrl::Settings& settings);

}  // namespace highd
