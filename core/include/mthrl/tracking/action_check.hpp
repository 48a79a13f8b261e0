#pragma once
// The validation every guidance plugin applies to a high-level action before building from it.

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"

namespace mthrl::tracking {

// Returns `action` with each parameter clamped into its bounds in `space`. Throws
// std::invalid_argument when the option is not in [0, options), the parameter count differs from
// the option's, or a parameter is NaN or infinite: those are bugs upstream, never clamped.
MTHRL_API HighAction clamp_action(const HighAction& action, const HighActionSpace& space);

}  // namespace mthrl::tracking
