#include "mthrl/driving/idm.hpp"

#include <cmath>

#include "mthrl/driving/math.hpp"

namespace mthrl::driving {

double idm_desired_gap(const IdmParams& params, double speed, double closing_speed) {
  const double ab = -params.comfort_acc_max * params.comfort_acc_min;
  return params.distance_wanted + speed * params.time_wanted +
         speed * closing_speed / (2 * std::sqrt(ab));
}

double idm_free_acceleration(const IdmParams& params, double speed, double target_speed) {
  const double ratio = std::max(speed, 0.0) / std::abs(not_zero(target_speed));
  return params.comfort_acc_max * (1 - std::pow(ratio, params.delta));
}

double idm_acceleration(const IdmParams& params, double speed, double target_speed,
                        const IdmLeader* leader) {
  double acceleration = idm_free_acceleration(params, speed, target_speed);
  if (leader != nullptr) {
    const double ratio =
        idm_desired_gap(params, speed, leader->closing_speed) / not_zero(leader->distance);
    acceleration -= params.comfort_acc_max * (ratio * ratio);
  }
  return acceleration;
}

}  // namespace mthrl::driving
