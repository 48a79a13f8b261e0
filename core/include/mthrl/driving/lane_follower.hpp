#pragma once
// highway-env's low-level controllers (ControlledVehicle): a cascaded lateral controller that
// steers onto a lane centreline, and a proportional speed controller.
//
// Lateral cascade, for a vehicle at lateral offset r from the target lane, heading psi, speed v:
//   lateral speed command    v_r   = -K_lat r                         (K_lat = 1 / tau_lateral)
//   heading command          psi_c = asin(clip(v_r / v, -1, 1)), clipped to +-max_heading_offset
//   heading reference        psi_r = lane heading at s + v tau_pursuit, plus psi_c
//   heading rate command     w     = K_psi wrap(psi_r - psi)          (K_psi = 1 / tau_heading)
//   slip angle               beta  = asin(clip(L / 2 / v w, -1, 1))
//   steering angle           delta = atan(2 tan beta), clipped to +-max_steering
// Speeds are kept away from zero (not_zero). The inputs are plain numbers so path trackers other
// than highway-env's lanes can use it (give the offset and heading of any reference line).

#include "mthrl/export.hpp"

namespace mthrl::driving {

// Gains and limits; the defaults are highway-env 1.12.1's ControlledVehicle.
struct LaneFollowerParams {
  double tau_lateral = 0.6;                         // [s]
  double tau_heading = 0.2;                         // [s]
  double tau_pursuit = 0.1;                         // look-ahead time for the lane heading [s]
  double tau_acceleration = 0.6;                    // speed controller time constant [s]
  double max_heading_offset = 0.78539816339744831;  // pi/4 [rad]
  double max_steering = 1.0471975511965976;         // pi/3 [rad]
  double vehicle_length = 5.0;                      // L of the bicycle model [m]
};

// Where the vehicle is relative to the reference line it should follow.
struct LaneTrackingInput {
  double lateral_offset = 0;       // r: signed offset from the line, positive to +y [m]
  double future_lane_heading = 0;  // line heading at s + speed * tau_pursuit [rad]
  double heading = 0;              // vehicle heading [rad]
  double speed = 0;                // vehicle speed [m/s]
};

// The steering angle of the lateral cascade above [rad].
MTHRL_API double lane_steering(const LaneFollowerParams& params, const LaneTrackingInput& input);

// Proportional speed control: (target_speed - speed) / tau_acceleration [m/s^2].
MTHRL_API double speed_control(const LaneFollowerParams& params, double target_speed, double speed);

}  // namespace mthrl::driving
