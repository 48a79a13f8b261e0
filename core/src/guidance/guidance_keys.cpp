#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::guidance {

std::vector<KeySpec> path_keys() {
  const SamplingOptions d;
  const EncodingOptions e;
  return {
      KeySpec::integer("path.points", d.points).in_range(2, 1000).doc("path points g"),
      KeySpec::real("path.period", d.period).above(0).doc("time between path points [s]"),
      KeySpec::real("path.min_speed", d.min_speed)
          .above(0)
          .doc("points are spaced at max(min_speed, ego speed) * period [m/s]"),
      KeySpec::real("encoding.x_scale", e.x_scale).above(0).doc("longitudinal scale [m]"),
      KeySpec::real("encoding.y_scale", e.y_scale).above(0).doc("lateral scale [m]"),
      KeySpec::real("encoding.heading_scale", e.heading_scale).above(0).doc("heading scale [rad]"),
      KeySpec::real("encoding.speed_scale", e.speed_scale).above(0).doc("speed scale [m/s]"),
  };
}

SamplingOptions read_sampling(const Settings& s) {
  return {static_cast<int>(s.integer("path.points")), s.real("path.period"),
          s.real("path.min_speed")};
}

EncodingOptions read_encoding(const Settings& s) {
  return {s.real("encoding.x_scale"), s.real("encoding.y_scale"), s.real("encoding.heading_scale"),
          s.real("encoding.speed_scale")};
}

std::vector<KeySpec> distance_bound_keys() {
  const DistanceBoundsOptions d;
  return {
      KeySpec::real("bounds.min_turning_radius", d.min_turning_radius)
          .above(0)
          .doc("R0: x_min >= sqrt|4 R0 r_c - r_c^2| [m]"),
      KeySpec::real("bounds.braking", d.braking).above(0).doc("b: x_min >= v^2 / (2 b) [m/s^2]"),
      KeySpec::real("bounds.floor", d.floor).above(0).doc("x_min >= floor [m]"),
  };
}

DistanceBoundsOptions read_distance_bounds(const Settings& s) {
  return {s.real("bounds.min_turning_radius"), s.real("bounds.braking"), s.real("bounds.floor")};
}

void append_keys(std::vector<KeySpec>& keys, std::vector<KeySpec> more) {
  for (KeySpec& k : more) keys.push_back(std::move(k));
}

}  // namespace mthrl::guidance
