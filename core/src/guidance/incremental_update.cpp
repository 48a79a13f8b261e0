#include "mthrl/guidance/incremental_update.hpp"

#include "move_points.hpp"

namespace mthrl::guidance {

void reexpress(MotionGuidance& guidance, const FrenetOrigin& now) {
  detail::move_points(guidance, now, [](std::size_t, const PathPoint&) {});
}

}  // namespace mthrl::guidance
