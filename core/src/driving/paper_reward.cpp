#include "mthrl/driving/paper_reward.hpp"

#include <algorithm>
#include <cmath>

namespace mthrl::driving {

double paper_reward(const PaperRewardParams& p, const PaperRewardInput& in) {
  const double safety = p.violation * (in.violation ? 1.0 : 0.0);
  const double efficiency =
      p.efficiency * (1 - std::abs(in.speed - p.target_speed) / p.target_speed -
                      std::max(0.0, (p.min_speed - in.speed) / p.min_speed));
  const double consistency =
      -(p.steering * std::abs(in.steering) +
        p.steering_change * std::abs(in.steering - in.last_steering)) -
      (p.acceleration * std::abs(in.acceleration) +
       p.acceleration_change * std::abs(in.acceleration - in.last_acceleration));
  return safety + efficiency + consistency;
}

}  // namespace mthrl::driving
