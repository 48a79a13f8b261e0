#include "mthrl/tracking/path_guidance.hpp"

#include <algorithm>
#include <cmath>

namespace mthrl::tracking {

QuinticConditions target_conditions(double heading, double distance, double lateral) {
  const double h = std::clamp(heading, -kMaxStartHeading, kMaxStartHeading);
  return {distance, {0.0, std::tan(h), 0.0}, {lateral, 0.0, 0.0}};
}

namespace {

// The path's point at longitudinal distance x, continued straight past its end.
PathPoint point_at(const Quintic& path, double x) {
  const EndState end = path.state(std::min(x, path.length));
  const double beyond = std::max(0.0, x - path.length);
  return {x, end.y + end.slope * beyond, std::atan(end.slope), 0.0, 0.0};
}

}  // namespace

std::vector<PathPoint> sample_path(const Quintic& path, double speed,
                                   const SamplingOptions& options) {
  const double spacing_speed = std::max(options.min_speed, std::abs(speed));
  std::vector<PathPoint> points(options.points);
  for (int j = 0; j < options.points; ++j) {
    const double t = j * options.period;
    points[j] = point_at(path, t * spacing_speed);
    points[j].speed = spacing_speed;
    points[j].time = t;
  }
  return points;
}

MotionGuidance make_path_guidance(const Quintic& path, const FrenetOrigin& frame, int target_lane,
                                  double speed, const SamplingOptions& options) {
  MotionGuidance g;
  g.frame = frame;
  g.target_lane = target_lane;
  g.points = sample_path(path, speed, options);
  g.target = point_at(path, path.length);
  g.target.speed = g.points.front().speed;
  g.target.time = path.length / g.target.speed;
  return g;
}

}  // namespace mthrl::tracking
