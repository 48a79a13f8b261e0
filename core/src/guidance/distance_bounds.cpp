#include "mthrl/guidance/distance_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mthrl::guidance {

DistanceInterval distance_bounds(double lateral_offset, double speed,
                                 const DistanceBoundsOptions& options) {
  if (!std::isfinite(lateral_offset) || !std::isfinite(speed)) {
    throw std::invalid_argument("distance_bounds: non-finite lateral offset or speed");
  }
  const double r = std::abs(lateral_offset);
  const double turning = std::sqrt(std::abs(4 * options.min_turning_radius * r - r * r));
  const double braking = speed * speed / (2 * options.braking);
  const double low = std::max({options.floor, turning, braking});
  return {low, std::max(low, r * std::abs(speed))};
}

}  // namespace mthrl::guidance
