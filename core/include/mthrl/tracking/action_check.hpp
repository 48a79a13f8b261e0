#pragma once
// The validation every guidance plugin applies to a high-level action before building from it.

#include <cstddef>

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"

namespace mthrl::tracking {

// Returns `action` with each parameter clamped into its bounds in `space`. Throws
// std::invalid_argument when the option is not in [0, options), the parameter count differs from
// the option's, or a parameter is NaN or infinite: those are bugs upstream, never clamped.
MTHRL_API HighAction clamp_action(const HighAction& action, const HighActionSpace& space);

// The two halves of clamp_action(), for a build() that computes the bounds of the chosen option
// only, without a HighActionSpace. check_action_shape() throws as clamp_action() does when the
// option is not in [0, option_count) or the action does not have `param_count` parameters;
// clamp_parameter() returns action.params[index] clamped into [low, high] and throws when it is
// NaN or infinite.
MTHRL_API void check_action_shape(const HighAction& action, int option_count,
                                  std::size_t param_count);
MTHRL_API double clamp_parameter(const HighAction& action, std::size_t index, double low,
                                 double high);

}  // namespace mthrl::tracking
