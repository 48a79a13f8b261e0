#pragma once
// Test support: configs from YAML and hand-built scenes on a straight road.

#include <string>
#include <vector>

#include "env_config.hpp"
#include "mthrl/config/schema.hpp"
#include "simulation.hpp"

namespace highway::testing {

// The highway config of an `env:` section's YAML body (keys only, no `plugin:`).
inline HighwayConfig highway_config(const std::string& yaml) {
  mthrl::PluginDescriptor d;
  d.name = "highway";
  d.keys = highway_keys().specs();
  return read_highway_config(mthrl::make_settings(d, yaml, "env"));
}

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
