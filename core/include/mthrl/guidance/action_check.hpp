#pragma once
// The validation every guidance plugin applies to a high-level action before building from it.

#include <cstddef>

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"

namespace mthrl::guidance {

// The validation every build() applies to a high-level action. check_action_shape() throws
// std::invalid_argument when the option is not in [0, option_count) or the action does not have
// `param_count` parameters; clamp_parameter() returns action.params[index] clamped into
// [low, high] and throws std::invalid_argument when it is NaN or infinite. Those are bugs
// upstream, never clamped. A build() computes the bounds of the chosen option only.
MTHRL_API void check_action_shape(const HighAction& action, int option_count,
                                  std::size_t param_count);
MTHRL_API double clamp_parameter(const HighAction& action, std::size_t index, double low,
                                 double high);

}  // namespace mthrl::guidance
