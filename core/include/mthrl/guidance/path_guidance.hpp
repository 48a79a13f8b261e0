#pragma once
// From a quintic to MotionGuidance: the boundary conditions of a path that starts at the ego and
// ends parallel to the lanes at a target point, and the sampling of the path into g points (the
// authors' prototype: 21 points, 0.2 s apart at speed max(5, v), docs/algorithms.md).

#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/guidance/quintic.hpp"

namespace mthrl::guidance {

struct SamplingOptions {
  int points = 21;         // g
  double period = 0.2;     // time between consecutive points [s]
  double min_speed = 5.0;  // the spacing speed is max(min_speed, ego speed) [m/s]
};

// The ego's heading relative to the lane is clamped to +-kMaxStartHeading before tan() so that a
// spinning ego still gets a finite path (the paper's y'(0) = tan(heading)).
inline constexpr double kMaxStartHeading = 1.0471975511965976;  // pi/3

// y(0) = 0, y'(0) = tan(heading), y''(0) = 0, y(distance) = lateral, y'(distance) = 0,
// y''(distance) = 0: the paper's path from the ego to (x_g, y_g), arriving along the lane.
MTHRL_API QuinticConditions target_conditions(double heading, double distance, double lateral);

// Points x_j = j * period * v_s, j = 0..points-1, v_s = max(min_speed, speed), each with
// heading atan(y') (fast_atan.hpp), speed v_s and time j * period, written over `out` (resized to
// `points`, so its storage is reused). Beyond path.length the path goes on straight from its end
// state (along the target lane when the end slope is 0).
MTHRL_API void sample_path(const Quintic& path, double speed, const SamplingOptions& options,
                           std::vector<PathPoint>& out);

// Makes `out` a guidance along `path` in `frame`: sampled points (sample_path() into out.points),
// the target point at x = path.length, and the target lane. The caller fills `action` and
// `observed`.
MTHRL_API void fill_path_guidance(const Quintic& path, const FrenetOrigin& frame, int target_lane,
                                  double speed, const SamplingOptions& options,
                                  MotionGuidance& out);

}  // namespace mthrl::guidance
