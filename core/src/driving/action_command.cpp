#include "mthrl/driving/action_command.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mthrl/driving/math.hpp"

namespace mthrl::driving {

void set_action_spec(const ActionBox& box, EnvSpec* spec) {
  spec->action.low = {-box.max_steering, -box.max_acceleration};
  spec->action.high = {box.max_steering, box.max_acceleration};
  spec->action_names = {"steering", "acceleration"};
}

BicycleCommand action_command(std::span<const double> action, const ActionBox& box,
                              const char* env) {
  if (action.size() != 2) {
    throw std::invalid_argument(std::string(env) + ": the action has size " +
                                std::to_string(action.size()) + ", expected 2");
  }
  for (double a : action) {
    if (!std::isfinite(a)) {
      throw std::invalid_argument(std::string(env) + ": the action [" + std::to_string(action[0]) +
                                  ", " + std::to_string(action[1]) + "] is not finite");
    }
  }
  return {clip(action[1], -box.max_acceleration, box.max_acceleration),
          clip(action[0], -box.max_steering, box.max_steering)};
}

}  // namespace mthrl::driving
