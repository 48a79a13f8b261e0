#pragma once
// The environment part of the paper's low-level reward (Eq. 20, as docs/paper-reading.md reads it),
// shared by every env that offers it (highway, highd):
//   R   = R_s + R_e + R_c
//   R_s = violation f_v                                    (f_v: collision or off road; the
//                                                          -5 (K_h + K_l) risk terms come from
//                                                          the safety module via the runner)
//   R_e = efficiency (1 - |v - v*| / v* - max(0, (v_p - v) / v_p))
//   R_c = -(steering |delta| + steering_change |d delta|)
//         -(acceleration |a| + acceleration_change |d a|)
// with d = change from the previous step's command (zero before the first step). Defaults are
// the paper's: violation -10, v* = 18 m/s, v_p = 5 m/s, weights 1, 0.5, 0.2, 0.5, 0.2.
// paper_reward_keys() declares the weights as config keys (an env includes them under `reward`).

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"

namespace mthrl::driving {

struct PaperRewardParams {
  double violation = -10.0;
  double target_speed = 18.0;  // v* [m/s]
  double min_speed = 5.0;      // v_p [m/s]
  double efficiency = 1.0;
  double steering = 0.5, steering_change = 0.2;
  double acceleration = 0.5, acceleration_change = 0.2;
};

struct PaperRewardInput {
  bool violation = false;
  double speed = 0;                                 // ego speed [m/s]
  double steering = 0, acceleration = 0;            // this step's command
  double last_steering = 0, last_acceleration = 0;  // the previous step's command
};

MTHRL_API double paper_reward(const PaperRewardParams& params, const PaperRewardInput& in);

// The keys of PaperRewardParams: violation, target_speed, min_speed, efficiency, steering,
// steering_change, acceleration, acceleration_change.
inline KeyTable<PaperRewardParams> paper_reward_keys() {
  using O = PaperRewardParams;
  return {
      KeySpec::real("violation", &O::violation).doc("paper: weight of the violation flag"),
      KeySpec::real("target_speed", &O::target_speed).above(0).doc("paper: v* [m/s]"),
      KeySpec::real("min_speed", &O::min_speed).above(0).doc("paper: v_p [m/s]"),
      KeySpec::real("efficiency", &O::efficiency).doc("paper: weight of R_e"),
      KeySpec::real("steering", &O::steering).doc("paper: weight of |steering|"),
      KeySpec::real("steering_change", &O::steering_change)
          .doc("paper: weight of |steering change|"),
      KeySpec::real("acceleration", &O::acceleration).doc("paper: weight of |acceleration|"),
      KeySpec::real("acceleration_change", &O::acceleration_change)
          .doc("paper: weight of |acceleration change|"),
  };
}

}  // namespace mthrl::driving
