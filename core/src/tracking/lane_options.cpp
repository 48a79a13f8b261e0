#include "mthrl/tracking/lane_options.hpp"

#include <algorithm>
#include <stdexcept>

namespace mthrl::tracking {

const char* lane_option_name(int option) {
  static const char* const kNames[kLaneOptionCount] = {"left", "keep", "right"};
  if (option < 0 || option >= kLaneOptionCount) throw std::out_of_range("lane option");
  return kNames[option];
}

int target_lane(int ego_lane, int option, int lane_count) {
  return std::clamp(ego_lane + option - kKeepLane, 0, lane_count - 1);
}

int lane_option(int from_lane, int to_lane) {
  return kKeepLane + std::clamp(to_lane - from_lane, -1, 1);
}

}  // namespace mthrl::tracking
