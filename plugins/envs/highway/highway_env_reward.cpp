#include "highway_env_reward.hpp"

#include <algorithm>

#include "mthrl/driving/math.hpp"

namespace highway {

bool on_road(const Simulation& sim, int index) {
  const Vehicle& v = sim.vehicle(index);
  return sim.road().on_road(v.lane, v.x, v.y);
}

HighwayEnvReward highway_env_reward(const Simulation& sim, const HighwayEnvRewardParams& p) {
  using mthrl::driving::clip;
  using mthrl::driving::lmap;
  const Vehicle& ego = sim.vehicle(0);
  // A controlled (IDM) ego is rewarded for its target lane, a plain one for its lane.
  const int lane = ego.is_idm() ? ego.target_lane : ego.lane;
  HighwayEnvReward r;
  r.collision = ego.crashed ? 1.0 : 0.0;
  r.right_lane = lane / static_cast<double>(std::max(sim.road().lane_count() - 1, 1));
  r.high_speed = clip(lmap(ego.speed * ego.cos_heading, p.speed_low, p.speed_high, 0, 1), 0, 1);
  r.on_road = on_road(sim, 0) ? 1.0 : 0.0;
  double reward =
      0 + p.collision * r.collision + p.right_lane * r.right_lane + p.high_speed * r.high_speed;
  if (p.normalize) reward = lmap(reward, p.collision, p.high_speed + p.right_lane, 0, 1);
  r.reward = reward * r.on_road;
  return r;
}

}  // namespace highway
