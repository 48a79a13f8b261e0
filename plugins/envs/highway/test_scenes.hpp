#pragma once
// Test support: hand-built scenes on a straight road.

#include <vector>

#include "simulation.hpp"

namespace highway::testing {

// A vehicle on the centre of `lane` at x = s (lane width 4), heading 0.
inline Vehicle on_lane(const Road& road, int lane, double s, double speed, bool idm) {
  Vehicle v;
  road.lane(lane).position(s, 0, &v.x, &v.y);
  v.speed = speed;
  place_vehicle(road, &v);
  if (idm) {
    v.behaviour = Behaviour::kIdm;
    v.has_target_speed = true;
    v.target_speed = speed;
  }
  return v;
}

inline Road three_lanes() { return Road(3, 4.0, 10000.0, 30.0); }

}  // namespace highway::testing
