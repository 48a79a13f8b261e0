#pragma once
// The incremental update of Eq. 5: as the ego moves during T_h, the guidance's points stay fixed
// in the world and are re-expressed about the ego's new position.

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"

namespace mthrl::guidance {

// Moves the frame of `guidance` to `now` (which must use the same reference lane): every point
// and the target shift by the ego's Frenet displacement, times count from now.time, and points
// the ego has passed (x < 0) are dropped from the front, keeping at least the last one. Headings
// are relative to the lane and do not change. Throws std::invalid_argument when now.lane differs
// from guidance.frame.lane.
MTHRL_API void reexpress(MotionGuidance& guidance, const FrenetOrigin& now);

}  // namespace mthrl::guidance
