#include "mthrl/driving/stanley.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mthrl/driving/math.hpp"
#include "mthrl/guidance/ego_frame.hpp"

namespace mthrl::driving {

StanleyCommand stanley(std::span<const PathPoint> points, double heading, double speed,
                       const StanleyOptions& options) {
  if (points.empty()) throw std::invalid_argument("stanley: empty path");
  StanleyCommand c;
  double best = INFINITY;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = std::hypot(points[i].x, points[i].y);
    if (d < best) best = d, c.nearest = i;
  }
  const PathPoint& p = points[c.nearest];
  // Offset of the path from the ego along the path's left normal (-sin, cos).
  c.cross_track_error = -p.x * std::sin(p.heading) + p.y * std::cos(p.heading);
  c.heading_error = driving::wrap_to_pi(p.heading - heading);
  const double raw = c.heading_error + std::atan2(options.gain * c.cross_track_error, speed);
  c.steering = std::clamp(raw, -options.max_steering, options.max_steering);
  return c;
}

StanleyCommand stanley(const MotionGuidance& guidance, const DrivingScene& scene,
                       const StanleyOptions& options) {
  return stanley(guidance.points, guidance::ego_heading_in_lane(scene, guidance.frame.lane),
                 scene.ego().speed, options);
}

}  // namespace mthrl::driving
