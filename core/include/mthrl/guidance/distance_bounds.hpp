#pragma once
// Bounds of the longitudinal distance x_d of a target point (the paper's A_h, Eq. 17), with the
// values of the authors' prototype (docs/algorithms.md):
//
//   x_min = max(d_floor, sqrt|4 R0 |r_c| - r_c^2|, v^2 / (2 b))
//   x_max = max(x_min, |r_c| v)
//
// r_c is the lateral offset of the target-lane centre, v the ego's speed, R0 the minimum turning
// radius (L / (2 sin(pi/6)) = 5 m for a 5 m car), b = 3.70 m/s^2 the braking deceleration. The
// first term is the shortest two-arc manoeuvre of radius R0 that covers r_c, the third the
// braking distance. The prototype writes the first term with a signed r_c, which would give left
// and right different bounds for the same manoeuvre; the geometry is symmetric, so |r_c| is used.
// d_floor (5 m) is ours: without it a centred ego at standstill would get
// x_min = 0, a degenerate path. The paper prints e^{|v|+w} as the upper bound, which is garbled;
// the prototype's |r_c| v is used instead. Note x_max = x_min whenever |r_c| v <= x_min, e.g.
// keeping a lane while centred: the distance is then fixed.

#include "mthrl/export.hpp"

namespace mthrl::guidance {

struct DistanceBoundsOptions {
  double min_turning_radius = 5.0;  // R0 [m]
  double braking = 3.70;            // b [m/s^2]
  double floor = 5.0;               // d_floor [m]
};

struct DistanceInterval {
  double low = 0;
  double high = 0;
};

// Throws std::invalid_argument for a non-finite offset or speed.
MTHRL_API DistanceInterval distance_bounds(double lateral_offset, double speed,
                                           const DistanceBoundsOptions& options = {});

}  // namespace mthrl::guidance
