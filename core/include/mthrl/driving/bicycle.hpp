#pragma once
// The kinematic bicycle model of highway-env (Kong et al. 2015, centre-of-gravity reference, front
// steering, equal axle distances), integrated with explicit Euler from the pre-step state:
//
//   beta = atan(tan(delta) / 2)                     slip angle at the centre of gravity
//   x   += v cos(psi + beta) dt,  y += v sin(psi + beta) dt
//   psi += v sin(beta) / (L / 2) dt                 (not wrapped)
//   v   += a dt
//
// and highway-env's command clipping, which edits the command IN PLACE: the clipped command is
// what the vehicle keeps until the next command arrives.

#include "mthrl/export.hpp"

namespace mthrl::driving {

struct BicycleState {
  double x = 0, y = 0;
  double heading = 0;  // psi [rad]
  double speed = 0;    // v [m/s], signed
};

struct BicycleCommand {
  double acceleration = 0;  // a [m/s^2]
  double steering = 0;      // delta, front wheel angle [rad]
};

// Vehicle constants; the defaults are highway-env 1.12.1's Vehicle.
struct BicycleParams {
  double length = 5.0;       // L [m]
  double max_speed = 40.0;   // [m/s]
  double min_speed = -40.0;  // [m/s]
};

// highway-env's clip_actions: a crashed vehicle gets steering 0 and a = -v; above max_speed the
// acceleration is limited to (max_speed - v), below min_speed raised to (min_speed - v).
MTHRL_API void clip_command(const BicycleParams& params, double speed, bool crashed,
                            BicycleCommand* command);

// The slip angle beta = atan(tan(delta) / 2) of a steering angle delta (exactly 0 for 0).
MTHRL_API double bicycle_slip(double steering);
// The yaw rate v sin(beta) / (L / 2) [rad/s]; speed times it is the lateral acceleration.
MTHRL_API double bicycle_yaw_rate(const BicycleParams& params, double speed, double steering);

// One explicit Euler step of `dt` seconds with the command as given (not clipped here).
MTHRL_API void bicycle_step(const BicycleParams& params, const BicycleCommand& command, double dt,
                            BicycleState* state);

}  // namespace mthrl::driving
