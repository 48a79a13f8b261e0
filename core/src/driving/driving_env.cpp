#include "mthrl/driving/driving_env.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mthrl/driving/math.hpp"

namespace mthrl::driving {

EnvSpec driving_env_spec(const ActionBox& box, std::size_t observation_size, int policy_frequency,
                         double duration) {
  EnvSpec spec;
  spec.observation_size = observation_size;
  spec.action.low = {-box.max_steering, -box.max_acceleration};
  spec.action.high = {box.max_steering, box.max_acceleration};
  spec.action_names = {"steering", "acceleration"};
  spec.control_period = 1.0 / policy_frequency;
  spec.max_episode_time = duration;
  return spec;
}

void check_observation_buffer(std::size_t size, const EnvSpec& spec, const char* env) {
  if (size != spec.observation_size) {
    throw std::invalid_argument(std::string(env) + ": the observation buffer has size " +
                                std::to_string(size) + ", expected " +
                                std::to_string(spec.observation_size));
  }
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
