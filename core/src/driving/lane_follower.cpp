#include "mthrl/driving/lane_follower.hpp"

#include <cmath>

#include "mthrl/driving/math.hpp"

namespace mthrl::driving {
namespace {

// asin/atan/tan of an exact zero are that zero (sign included); skipping the call keeps results
// identical and makes straight driving, the common case, cheap.
double fast_asin(double x) { return x == 0 ? x : std::asin(x); }
double fast_atan(double x) { return x == 0 ? x : std::atan(x); }
double fast_tan(double x) { return x == 0 ? x : std::tan(x); }

}  // namespace

double lane_steering(const LaneFollowerParams& params, const LaneTrackingInput& in) {
  const double kp_lateral = 1 / params.tau_lateral;
  const double kp_heading = 1 / params.tau_heading;
  const double speed = not_zero(in.speed);
  // Lateral position -> lateral speed -> heading offset.
  const double lateral_speed_command = -kp_lateral * in.lateral_offset;
  const double heading_command = fast_asin(clip(lateral_speed_command / speed, -1, 1));
  const double heading_ref =
      in.future_lane_heading +
      clip(heading_command, -params.max_heading_offset, params.max_heading_offset);
  // Heading -> heading rate -> slip angle -> steering angle.
  const double heading_rate_command = kp_heading * wrap_to_pi(heading_ref - in.heading);
  const double slip_angle =
      fast_asin(clip(params.vehicle_length / 2 / speed * heading_rate_command, -1, 1));
  const double steering = fast_atan(2 * fast_tan(slip_angle));
  return clip(steering, -params.max_steering, params.max_steering);
}

double speed_control(const LaneFollowerParams& params, double target_speed, double speed) {
  return (1 / params.tau_acceleration) * (target_speed - speed);
}

}  // namespace mthrl::driving
