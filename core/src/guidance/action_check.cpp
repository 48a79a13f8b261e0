#include "mthrl/guidance/action_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mthrl::guidance {

void check_action_shape(const HighAction& action, int option_count, std::size_t param_count) {
  if (action.option < 0 || action.option >= option_count) {
    throw std::invalid_argument("guidance: option " + std::to_string(action.option) +
                                " is not in [0, " + std::to_string(option_count) + ")");
  }
  if (action.params.size() != param_count) {
    throw std::invalid_argument("guidance: option " + std::to_string(action.option) + " takes " +
                                std::to_string(param_count) + " parameters, got " +
                                std::to_string(action.params.size()));
  }
}

double clamp_parameter(const HighAction& action, std::size_t index, double low, double high) {
  const double value = action.params.at(index);
  if (!std::isfinite(value)) {
    throw std::invalid_argument("guidance: parameter " + std::to_string(index) + " of option " +
                                std::to_string(action.option) + " is not finite");
  }
  return std::clamp(value, low, high);
}

}  // namespace mthrl::guidance
