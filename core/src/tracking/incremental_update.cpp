#include "mthrl/tracking/incremental_update.hpp"

#include <stdexcept>
#include <vector>

namespace mthrl::tracking {

namespace {

void shift(PathPoint& p, double ds, double dr, double dt) {
  p.x -= ds;
  p.y -= dr;
  p.time -= dt;
}

}  // namespace

void reexpress(MotionGuidance& guidance, const FrenetOrigin& now) {
  if (now.lane != guidance.frame.lane) {
    throw std::invalid_argument("reexpress: the new origin must use the guidance's reference lane");
  }
  const double ds = now.s - guidance.frame.s;
  const double dr = now.r - guidance.frame.r;
  const double dt = now.time - guidance.frame.time;
  shift(guidance.target, ds, dr, dt);

  // Points whose new x would be negative leave from the front (the last one stays); the others
  // are shifted and moved forward in the same pass.
  std::vector<PathPoint>& points = guidance.points;
  std::size_t passed = 0;
  while (passed + 1 < points.size() && points[passed].x - ds < 0) ++passed;
  for (std::size_t j = passed; j < points.size(); ++j) {
    PathPoint p = points[j];
    shift(p, ds, dr, dt);
    points[j - passed] = p;
  }
  points.resize(points.size() - passed);
  guidance.frame = now;
}

}  // namespace mthrl::tracking
