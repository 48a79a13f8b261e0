#pragma once
// Key tables shared by the guidance plugins, declared once so that every plugin spells and
// documents them the same way. A plugin whose Options have the members `sampling` and
// `encoding` (and `bounds`) takes them all in one call:
//
//   table.include(guidance::path_keys<Options>());          // path.*, encoding.*
//   table.include(guidance::bounded_path_keys<Options>());  // path.*, encoding.*, bounds.*
//
//   path.points (21), path.period (0.2 s), path.min_speed (5 m/s)        -> SamplingOptions
//   encoding.x_scale (100 m), encoding.y_scale (8 m),
//   encoding.heading_scale (pi/4), encoding.speed_scale (40 m/s)          -> EncodingOptions
//   bounds.min_turning_radius (5 m), bounds.braking (3.7 m/s^2),
//   bounds.floor (5 m)                                                    -> DistanceBoundsOptions

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"
#include "mthrl/guidance/distance_bounds.hpp"
#include "mthrl/guidance/encoding.hpp"
#include "mthrl/guidance/path_guidance.hpp"

namespace mthrl::guidance {

MTHRL_API const KeyTable<SamplingOptions>& sampling_keys();
MTHRL_API const KeyTable<EncodingOptions>& encoding_keys();
MTHRL_API const KeyTable<DistanceBoundsOptions>& distance_bound_keys();

template <class Options>
KeyTable<Options> path_keys() {
  KeyTable<Options> table;
  table.include("path", &Options::sampling, sampling_keys());
  table.include("encoding", &Options::encoding, encoding_keys());
  return table;
}

template <class Options>
KeyTable<Options> bounded_path_keys() {
  KeyTable<Options> table = path_keys<Options>();
  table.include("bounds", &Options::bounds, distance_bound_keys());
  return table;
}

}  // namespace mthrl::guidance
