#include "mthrl/guidance/lane_options.hpp"

#include <stdexcept>

namespace mthrl::guidance {

const char* lane_option_name(int option) {
  static const char* const kNames[kLaneOptionCount] = {"left", "keep", "right"};
  if (option < 0 || option >= kLaneOptionCount) throw std::out_of_range("lane option");
  return kNames[option];
}

}  // namespace mthrl::guidance
