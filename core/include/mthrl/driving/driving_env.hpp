#pragma once
// What the driving envs (highway, highd) share at the Env interface: the action [steering (rad),
// acceleration (m/s^2)] in physical units, bounded by a box symmetric about zero; their EnvSpec;
// the check of observation buffers.

#include <span>

#include "mthrl/config/key_table.hpp"
#include "mthrl/driving/bicycle.hpp"
#include "mthrl/env.hpp"
#include "mthrl/export.hpp"

namespace mthrl::driving {

struct ActionBox {
  double max_steering = 0.52359877559829882;  // pi/6 [rad] (the paper's Eq. 18)
  double max_acceleration = 3.0;              // [m/s^2]
};

// The keys of an ActionBox (an env includes them under `action`): max_steering, max_acceleration.
inline KeyTable<ActionBox> action_box_keys() {
  return {
      KeySpec::real("max_steering", &ActionBox::max_steering)
          .above(0)
          .doc("steering bound of the action [rad] (paper: pi/6)"),
      KeySpec::real("max_acceleration", &ActionBox::max_acceleration)
          .above(0)
          .doc("acceleration bound of the action [m/s^2] (paper: 3)"),
  };
}

// The EnvSpec of a driving env: the action's bounds and names ("steering", "acceleration"), a
// control period of 1 / policy_frequency, `duration` as the time limit.
MTHRL_API EnvSpec driving_env_spec(const ActionBox& box, std::size_t observation_size,
                                   int policy_frequency, double duration);

// Throws std::invalid_argument, naming `env`, when an observation buffer of `size` values does
// not hold the spec's observation.
MTHRL_API void check_observation_buffer(std::size_t size, const EnvSpec& spec, const char* env);

// The command of an action, clipped to the box. Throws std::invalid_argument, naming `env`, for
// an action that is not of size 2 or not finite.
MTHRL_API BicycleCommand action_command(std::span<const double> action, const ActionBox& box,
                                        const char* env);

}  // namespace mthrl::driving
