#pragma once
// The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000) in highway-env's form.
//
//   a = a_max (1 - (max(v, 0) / |v0|)^delta) - a_max (d* / d)^2        (second term only with a
//   leader) d* = d0 + v T + v dv / (2 sqrt(a_max b))
//
// where v0 is the desired speed (kept away from zero), d the centre-to-centre distance to the
// leader along the follower's lane (kept away from zero), and dv the closing speed. highway-env
// uses the closing speed PROJECTED on the follower's heading, dv = (v_f - v_l) . dir_f, and does
// not clamp d* at d0. The functions here work on plain numbers so any model (a simulator, a
// rule-based policy, a safety prior) can use them.

#include "mthrl/export.hpp"

namespace mthrl::driving {

// IDM constants; the defaults are highway-env 1.12.1's IDMVehicle.
struct IdmParams {
  double acc_max = 6.0;           // |a| limit applied by the IDM vehicle [m/s^2]
  double comfort_acc_max = 3.0;   // a_max: maximum acceleration of the model [m/s^2]
  double comfort_acc_min = -5.0;  // -b: comfortable deceleration [m/s^2]
  double distance_wanted = 10.0;  // d0: jam distance, centre to centre (5 m + a 5 m length) [m]
  double time_wanted = 1.5;       // T: desired time headway [s]
  double delta = 4.0;             // acceleration exponent
};

// The leader as seen by the follower.
struct IdmLeader {
  double distance = 0;       // centre-to-centre distance along the follower's lane [m]
  double closing_speed = 0;  // follower minus leader velocity, projected on the follower [m/s]
};

// The closing speed highway-env uses: (v_follower - v_leader) . (cos psi_f, sin psi_f).
inline double projected_closing_speed(double follower_vx, double follower_vy, double leader_vx,
                                      double leader_vy, double follower_cos, double follower_sin) {
  return (follower_vx - leader_vx) * follower_cos + (follower_vy - leader_vy) * follower_sin;
}

// Desired gap d* for a follower at `speed` closing at `closing_speed` [m].
MTHRL_API double idm_desired_gap(const IdmParams& params, double speed, double closing_speed);

// Free-road term a_max (1 - (max(v, 0) / |not_zero(v0)|)^delta). `target_speed` is used as given;
// highway-env clips it to [0, lane speed limit] first (see idm_target_speed).
MTHRL_API double idm_free_acceleration(const IdmParams& params, double speed, double target_speed);

// The full IDM acceleration, without the +-acc_max clip; `leader` may be null (free road).
MTHRL_API double idm_acceleration(const IdmParams& params, double speed, double target_speed,
                                  const IdmLeader* leader);

// highway-env's desired speed: target speed clipped to [0, speed_limit].
inline double idm_target_speed(double target_speed, double speed_limit) {
  return target_speed < 0 ? 0 : (target_speed > speed_limit ? speed_limit : target_speed);
}

}  // namespace mthrl::driving
