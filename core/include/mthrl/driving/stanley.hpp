#pragma once
// Stanley path tracking, as in the authors' prototype (docs/algorithms.md):
//
//   delta = psi_path(i*) - psi + atan2(k e, v),   clipped to +-max_steering
//
// i* is the path point nearest the ego, e the signed cross-track error (positive when the path
// lies towards +y of the ego, so a positive delta steers towards it). The reference point is the
// vehicle's position (its centre in highway-env), not the front axle.

#include <cstddef>
#include <span>

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::driving {

struct StanleyOptions {
  double gain = 0.5;                         // k [1/s]
  double max_steering = 0.5235987755982988;  // pi/6 [rad]
};

struct StanleyCommand {
  double steering = 0;           // delta [rad], clipped
  double cross_track_error = 0;  // e [m]
  double heading_error = 0;      // psi_path(i*) - psi [rad]
  std::size_t nearest = 0;       // i*
};

// Tracks `points`, expressed in a frame whose origin is the ego; `heading` is the ego's heading
// in that frame, `speed` its speed. Throws std::invalid_argument for an empty path.
MTHRL_API StanleyCommand stanley(std::span<const PathPoint> points, double heading, double speed,
                                 const StanleyOptions& options = {});

// Tracks an up-to-date guidance (update()d to `scene`) with the ego of `scene`.
MTHRL_API StanleyCommand stanley(const MotionGuidance& guidance, const DrivingScene& scene,
                                 const StanleyOptions& options = {});

}  // namespace mthrl::driving
