#include "mthrl/rl/scene_consumer.hpp"

namespace mthrl {

// The key function: SceneConsumer's type information lives in libmthrl_core, so the host's
// dynamic_cast finds it in objects made by a plugin.
SceneConsumer::~SceneConsumer() = default;

}  // namespace mthrl
