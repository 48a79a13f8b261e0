#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::guidance {

const KeyTable<SamplingOptions>& sampling_keys() {
  using O = SamplingOptions;
  static const KeyTable<O> table = {
      KeySpec::integer("points", &O::points).in_range(2, 1000).doc("path points g"),
      KeySpec::real("period", &O::period).above(0).doc("time between path points [s]"),
      KeySpec::real("min_speed", &O::min_speed)
          .above(0)
          .doc("points are spaced at max(min_speed, ego speed) * period [m/s]"),
  };
  return table;
}

const KeyTable<EncodingOptions>& encoding_keys() {
  using O = EncodingOptions;
  static const KeyTable<O> table = {
      KeySpec::real("x_scale", &O::x_scale).above(0).doc("longitudinal scale [m]"),
      KeySpec::real("y_scale", &O::y_scale).above(0).doc("lateral scale [m]"),
      KeySpec::real("heading_scale", &O::heading_scale).above(0).doc("heading scale [rad]"),
      KeySpec::real("speed_scale", &O::speed_scale).above(0).doc("speed scale [m/s]"),
  };
  return table;
}

const KeyTable<DistanceBoundsOptions>& distance_bound_keys() {
  using O = DistanceBoundsOptions;
  static const KeyTable<O> table = {
      KeySpec::real("min_turning_radius", &O::min_turning_radius)
          .above(0)
          .doc("R0: x_min >= sqrt|4 R0 r_c - r_c^2| [m]"),
      KeySpec::real("braking", &O::braking).above(0).doc("b: x_min >= v^2 / (2 b) [m/s^2]"),
      KeySpec::real("floor", &O::floor).above(0).doc("x_min >= floor [m]"),
  };
  return table;
}

}  // namespace mthrl::guidance
