#include "mthrl/tracking/incremental_update.hpp"

#include "move_points.hpp"

namespace mthrl::tracking {

void reexpress(MotionGuidance& guidance, const FrenetOrigin& now) {
  detail::move_points(guidance, now, [](std::size_t, const PathPoint&) {});
}

}  // namespace mthrl::tracking
