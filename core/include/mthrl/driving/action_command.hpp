#pragma once
// The action of the driving envs (highway, highd): [steering (rad), acceleration (m/s^2)] in
// physical units, bounded by a box symmetric about zero.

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

// The action part of an EnvSpec: bounds and names ("steering", "acceleration").
MTHRL_API void set_action_spec(const ActionBox& box, EnvSpec* spec);

// The command of an action, clipped to the box. Throws std::invalid_argument, naming `env`, for
// an action that is not of size 2 or not finite.
MTHRL_API BicycleCommand action_command(std::span<const double> action, const ActionBox& box,
                                        const char* env);

}  // namespace mthrl::driving
