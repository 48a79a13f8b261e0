#pragma once
// The lateral options shared by the guidance plugins: 0 = "left" (towards lane id - 1, -w),
// 1 = "keep", 2 = "right" (towards lane id + 1, +w). Left and right follow highway-env, whose
// lane ids grow to the driver's right; in this SDK's frame that is towards +y (scene.hpp).

#include <algorithm>

#include "mthrl/export.hpp"

namespace mthrl::guidance {

inline constexpr int kLaneOptionCount = 3;
inline constexpr int kKeepLane = 1;

// "left", "keep" or "right". Throws std::out_of_range for another option.
MTHRL_API const char* lane_option_name(int option);

// The lane that `option` targets from `ego_lane`, clamped to [0, lane_count - 1]: asking for a
// lane beyond the road edge means keeping the current lane. Inline, as the next one: update()
// relabels with it every low-level step.
inline int target_lane(int ego_lane, int option, int lane_count) {
  return std::clamp(ego_lane + option - kKeepLane, 0, lane_count - 1);
}

// The option that leads from `from_lane` to `to_lane` (keep once they are equal); more than one
// lane away counts as one step in that direction.
inline int lane_option(int from_lane, int to_lane) {
  return kKeepLane + std::clamp(to_lane - from_lane, -1, 1);
}

}  // namespace mthrl::guidance
