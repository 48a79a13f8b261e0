#include "mthrl/rl/action_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mthrl::rl {

ActionScaling::ActionScaling(const Bounds& bounds) {
  if (bounds.low.size() != bounds.high.size() || bounds.low.empty()) {
    throw std::invalid_argument("rl::ActionScaling: bounds need equal, non-zero sizes");
  }
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const double lo = bounds.low[i], hi = bounds.high[i];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      throw std::invalid_argument("rl::ActionScaling: bound " + std::to_string(i) +
                                  " must be finite with low < high, got [" + std::to_string(lo) +
                                  ", " + std::to_string(hi) + "]");
    }
    centre_.push_back(0.5 * (lo + hi));
    half_.push_back(0.5 * (hi - lo));
  }
}

void ActionScaling::to_physical(std::span<const float> unit, std::span<double> physical) const {
  if (unit.size() != size() || physical.size() != size()) {
    throw std::invalid_argument("rl::ActionScaling::to_physical: wrong action size");
  }
  for (std::size_t i = 0; i < size(); ++i) physical[i] = centre_[i] + half_[i] * unit[i];
}

void ActionScaling::to_unit(std::span<const double> physical, std::span<float> unit) const {
  if (unit.size() != size() || physical.size() != size()) {
    throw std::invalid_argument("rl::ActionScaling::to_unit: wrong action size");
  }
  for (std::size_t i = 0; i < size(); ++i) {
    unit[i] = static_cast<float>(std::clamp((physical[i] - centre_[i]) / half_[i], -1.0, 1.0));
  }
}

}  // namespace mthrl::rl
