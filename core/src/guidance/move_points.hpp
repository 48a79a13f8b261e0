#pragma once
// The pass of the incremental update (Eq. 5) that reexpress() and the fused update-and-encode of
// GuidanceEncoder share, so that both drop and shift points the same way.

#include <stdexcept>
#include <vector>

#include "mthrl/guidance.hpp"

namespace mthrl::guidance::detail {

// Moves the frame of `guidance` to `now` (see reexpress()) and calls visit(k, point) for each
// point k that remains, after it has moved, in order.
template <class Visit>
void move_points(MotionGuidance& guidance, const FrenetOrigin& now, Visit&& visit) {
  if (now.lane != guidance.frame.lane) {
    throw std::invalid_argument("reexpress: the new origin must use the guidance's reference lane");
  }
  const double ds = now.s - guidance.frame.s;
  const double dr = now.r - guidance.frame.r;
  const double dt = now.time - guidance.frame.time;
  guidance.target.x -= ds;
  guidance.target.y -= dr;
  guidance.target.time -= dt;

  // Points whose new x would be negative leave from the front (the last one stays); the others
  // are shifted and moved forward in the same pass.
  std::vector<PathPoint>& points = guidance.points;
  const std::size_t n = points.size();
  PathPoint* p = points.data();
  std::size_t passed = 0;
  while (passed + 1 < n && p[passed].x - ds < 0) ++passed;
  for (std::size_t j = passed; j < n; ++j) {
    PathPoint q = p[j];
    q.x -= ds;
    q.y -= dr;
    q.time -= dt;
    p[j - passed] = q;
    visit(j - passed, q);
  }
  points.resize(n - passed);
  guidance.frame = now;
}

}  // namespace mthrl::guidance::detail
