#pragma once
// Key tables shared by the guidance plugins, declared once so that every plugin spells and
// documents them the same way. A plugin includes them under their prefixes:
//
//   table.include("path", &Options::sampling, guidance::sampling_keys());
//   table.include("encoding", &Options::encoding, guidance::encoding_keys());
//   table.include("bounds", &Options::bounds, guidance::distance_bound_keys());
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

}  // namespace mthrl::guidance
