#include "mthrl/guidance/path_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "mthrl/guidance/fast_atan.hpp"

namespace mthrl::guidance {

QuinticConditions target_conditions(double heading, double distance, double lateral) {
  const double h = std::clamp(heading, -kMaxStartHeading, kMaxStartHeading);
  return {distance, {0.0, std::tan(h), 0.0}, {lateral, 0.0, 0.0}};
}

namespace {

// The point of `path` at longitudinal distance x, continued straight past its end (u = 1 there,
// exactly). inverse_length = 1 / path.length keeps divisions out of the sampling loop, and
// selects instead of branches with fast_atan() let that loop vectorise.
PathPoint point_at(const Quintic& path, double inverse_length, double x) {
  const double u = x < path.length ? x * inverse_length : 1.0;
  const double slope = quintic_u1(path.a.data(), u) * inverse_length;
  const double beyond = x > path.length ? x - path.length : 0.0;
  return {x, quintic_u0(path.a.data(), u) + slope * beyond, fast_atan(slope), 0.0, 0.0};
}

}  // namespace

void sample_path(const Quintic& path, double speed, const SamplingOptions& options,
                 std::vector<PathPoint>& out) {
  const double spacing_speed = std::max(options.min_speed, std::abs(speed));
  const double inverse_length = 1.0 / path.length;
  out.resize(static_cast<std::size_t>(options.points));
  PathPoint* points = out.data();
  for (int j = 0; j < options.points; ++j) {
    const double t = j * options.period;
    points[j] = point_at(path, inverse_length, t * spacing_speed);
    points[j].speed = spacing_speed;
    points[j].time = t;
  }
}

void fill_path_guidance(const Quintic& path, const FrenetOrigin& frame, int target_lane,
                        double speed, const SamplingOptions& options, MotionGuidance& out) {
  out.frame = frame;
  out.target_lane = target_lane;
  sample_path(path, speed, options, out.points);
  out.target = point_at(path, 1.0 / path.length, path.length);
  out.target.speed = out.points.front().speed;
  out.target.time = path.length / out.target.speed;
}

}  // namespace mthrl::guidance
