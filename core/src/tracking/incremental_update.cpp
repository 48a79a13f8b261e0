#include "mthrl/tracking/incremental_update.hpp"

#include <stdexcept>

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
  for (PathPoint& p : guidance.points) shift(p, ds, dr, dt);
  shift(guidance.target, ds, dr, dt);

  std::size_t passed = 0;
  while (passed + 1 < guidance.points.size() && guidance.points[passed].x < 0) ++passed;
  guidance.points.erase(guidance.points.begin(), guidance.points.begin() + passed);
  guidance.frame = now;
}

}  // namespace mthrl::tracking
