#include "mthrl/rl/bootstrap_hook.hpp"

namespace mthrl::rl {

// The key function: the type information lives in libmthrl_core, so the host's dynamic_cast
// finds it in objects made by a plugin.
BootstrapTarget::~BootstrapTarget() = default;

}  // namespace mthrl::rl
