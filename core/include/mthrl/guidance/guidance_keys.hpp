#pragma once
// Config keys shared by the guidance plugins, declared once so that every plugin spells and
// documents them the same way, and their readers.
//
//   path.points (21), path.period (0.2 s), path.min_speed (5 m/s)        -> SamplingOptions
//   encoding.x_scale (100 m), encoding.y_scale (8 m),
//   encoding.heading_scale (pi/4), encoding.speed_scale (40 m/s)          -> EncodingOptions
//   bounds.min_turning_radius (5 m), bounds.braking (3.7 m/s^2),
//   bounds.floor (5 m)                                                    -> DistanceBoundsOptions

#include <vector>

#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/settings.hpp"
#include "mthrl/export.hpp"
#include "mthrl/guidance/distance_bounds.hpp"
#include "mthrl/guidance/encoding.hpp"
#include "mthrl/guidance/path_guidance.hpp"

namespace mthrl::guidance {

// The path.* and encoding.* keys, which every PathGuidanceBase plugin takes.
MTHRL_API std::vector<KeySpec> path_keys();
MTHRL_API SamplingOptions read_sampling(const Settings& settings);
MTHRL_API EncodingOptions read_encoding(const Settings& settings);

MTHRL_API std::vector<KeySpec> distance_bound_keys();
MTHRL_API DistanceBoundsOptions read_distance_bounds(const Settings& settings);

// Appends `more` to `keys`.
MTHRL_API void append_keys(std::vector<KeySpec>& keys, std::vector<KeySpec> more);

}  // namespace mthrl::guidance
