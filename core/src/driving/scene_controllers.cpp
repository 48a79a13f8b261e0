#include "mthrl/driving/scene_controllers.hpp"

#include <cmath>
#include <optional>

#include "mthrl/driving/math.hpp"

namespace mthrl::driving {

double lane_following_steering(const DrivingScene& scene, int target_lane,
                               const driving::LaneFollowerParams& params) {
  const VehicleState& ego = scene.ego();
  const Frenet f = scene.to_frenet(target_lane, ego.x, ego.y);
  driving::LaneTrackingInput in;
  in.lateral_offset = f.r;
  in.future_lane_heading = scene.lane_heading(target_lane, f.s + ego.speed * params.tau_pursuit);
  in.heading = ego.heading;
  in.speed = ego.speed;
  return driving::lane_steering(params, in);
}

double idm_ego_acceleration(const DrivingScene& scene, double target_speed,
                            const driving::IdmParams& params) {
  const VehicleState& ego = scene.ego();
  const double v0 = driving::idm_target_speed(target_speed, scene.speed_limit(ego.lane));
  const std::optional<VehicleState> front = scene.neighbour(ego.lane, Side::kFront);
  std::optional<driving::IdmLeader> leader;
  if (front) {
    const double gap =
        scene.to_frenet(ego.lane, front->x, front->y).s - scene.to_frenet(ego.lane, ego.x, ego.y).s;
    leader = driving::IdmLeader{
        gap, driving::projected_closing_speed(ego.vx(), ego.vy(), front->vx(), front->vy(),
                                              std::cos(ego.heading), std::sin(ego.heading))};
  }
  const double a = driving::idm_acceleration(params, ego.speed, v0, leader ? &*leader : nullptr);
  return driving::clip(a, -params.acc_max, params.acc_max);
}

}  // namespace mthrl::driving
