#include "rule_controllers.hpp"

#include <array>
#include <stdexcept>

#include "mthrl/driving/scene_controllers.hpp"
#include "mthrl/guidance/ego_frame.hpp"

namespace mthrl::rule {

ControlCommand pid_command(const DrivingScene& scene, const MotionGuidance* guidance,
                           const ControllerOptions& options) {
  const int lane = guidance ? guidance->target_lane : scene.ego().lane;
  const double target_speed = guidance ? guidance->target.speed : options.target_speed;
  return {driving::lane_following_steering(scene, lane, options.lane_follower),
          driving::speed_control(options.lane_follower, target_speed, scene.ego().speed)};
}

ControlCommand idm_stanley_command(const DrivingScene& scene, const MotionGuidance* guidance,
                                   const ControllerOptions& options) {
  const double acceleration =
      driving::idm_ego_acceleration(scene, options.target_speed, options.idm);
  if (guidance) {
    return {driving::stanley(*guidance, scene, options.stanley).steering, acceleration};
  }
  // The current lane's centreline: in the ego's frame on that lane it passes through
  // (0, -offset) along the lane, which is all Stanley needs to pick as the nearest point.
  const int lane = scene.ego().lane;
  const std::array<PathPoint, 1> centre = {PathPoint{.x = 0, .y = -scene.ego_centre_offset()}};
  const double heading = guidance::ego_heading_in_lane(scene, lane);
  return {driving::stanley(centre, heading, scene.ego().speed, options.stanley).steering,
          acceleration};
}

ControlCommand stanley_acceleration_command(const DrivingScene& scene,
                                            const MotionGuidance* guidance,
                                            const ControllerOptions& options) {
  if (guidance == nullptr || guidance->action.params.size() < 2) {
    throw std::logic_error(
        "rule: stanley_acceleration executes the acceleration of the guidance's action; it "
        "needs hybrid_quintic with acceleration_parameter: true");
  }
  return {driving::stanley(*guidance, scene, options.stanley).steering, guidance->action.params[1]};
}

ControlCommand controller_command(const DrivingScene& scene, const MotionGuidance* guidance,
                                  const ControllerOptions& options) {
  switch (options.controller) {
    case Controller::kPid:
      return pid_command(scene, guidance, options);
    case Controller::kIdmStanley:
      return idm_stanley_command(scene, guidance, options);
    case Controller::kStanleyAcceleration:
      return stanley_acceleration_command(scene, guidance, options);
  }
  throw std::logic_error("rule: unknown controller");
}

}  // namespace mthrl::rule
