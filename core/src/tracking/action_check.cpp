#include "mthrl/tracking/action_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mthrl::tracking {

HighAction clamp_action(const HighAction& action, const HighActionSpace& space) {
  const int count = static_cast<int>(space.options.size());
  if (action.option < 0 || action.option >= count) {
    throw std::invalid_argument("guidance: option " + std::to_string(action.option) +
                                " is not in [0, " + std::to_string(count) + ")");
  }
  const HighActionSpace::Option& bounds = space.options[action.option];
  if (action.params.size() != bounds.low.size()) {
    throw std::invalid_argument("guidance: option " + std::to_string(action.option) + " takes " +
                                std::to_string(bounds.low.size()) + " parameters, got " +
                                std::to_string(action.params.size()));
  }
  HighAction clamped = action;
  for (std::size_t i = 0; i < clamped.params.size(); ++i) {
    if (!std::isfinite(clamped.params[i])) {
      throw std::invalid_argument("guidance: parameter " + std::to_string(i) + " of option " +
                                  std::to_string(action.option) + " is not finite");
    }
    clamped.params[i] = std::clamp(clamped.params[i], bounds.low[i], bounds.high[i]);
  }
  return clamped;
}

}  // namespace mthrl::tracking
