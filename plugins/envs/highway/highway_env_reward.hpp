#pragma once
// highway-v0's reward and termination (HighwayEnv._rewards / _reward / _is_terminated):
//   R = collision_w crashed + right_lane_w lane / max(n_lanes - 1, 1)
//       + high_speed_w clip(lmap(v cos psi, speed_range, [0, 1]), 0, 1),
//   normalised by lmap(R, [collision_w, high_speed_w + right_lane_w], [0, 1]), times on_road.

#include "simulation.hpp"

namespace highway {

struct HighwayEnvRewardParams {
  double collision = -1.0;
  double right_lane = 0.1;
  double high_speed = 0.4;
  double speed_low = 20.0, speed_high = 30.0;  // reward_speed_range [m/s]
  bool normalize = true;
};

struct HighwayEnvReward {
  double reward = 0;
  double collision = 0;   // r_collision: 1 when the ego crashed
  double right_lane = 0;  // r_right_lane
  double high_speed = 0;  // r_high_speed
  double on_road = 0;     // r_on_road
};

HighwayEnvReward highway_env_reward(const Simulation& sim, const HighwayEnvRewardParams& params);

// highway-env's Vehicle.on_road for vehicle `index`: on its lane with margin 0.
bool on_road(const Simulation& sim, int index);

}  // namespace highway
