#include "mthrl/guidance/quintic.hpp"

#include <cmath>
#include <stdexcept>

namespace mthrl::guidance {

double Quintic::y(double x) const { return quintic_u0(a.data(), x / length); }

double Quintic::slope(double x) const { return quintic_u1(a.data(), x / length) / length; }

double Quintic::second(double x) const {
  return quintic_u2(a.data(), x / length) / (length * length);
}

double Quintic::curvature(double x) const {
  const double d1 = slope(x);
  return second(x) / std::pow(1.0 + d1 * d1, 1.5);
}

EndState Quintic::state(double x) const { return {y(x), slope(x), second(x)}; }

Quintic solve_quintic(const QuinticConditions& c) {
  const double values[] = {c.length, c.start.y,   c.start.slope, c.start.second,
                           c.end.y,  c.end.slope, c.end.second};
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("solve_quintic: non-finite condition");
  }
  if (c.length <= 0) throw std::invalid_argument("solve_quintic: length must be > 0");

  // The conditions at u = 0 give a0..a2 directly; what is left of y, dy/du and d2y/du2 at u = 1
  // (p, q, r below) is a 3x3 system in a3..a5 whose inverse is written out.
  const double l = c.length;
  Quintic q;
  q.length = l;
  q.a[0] = c.start.y;
  q.a[1] = c.start.slope * l;
  q.a[2] = 0.5 * c.start.second * l * l;
  const double p = c.end.y - q.a[0] - q.a[1] - q.a[2];
  const double s = c.end.slope * l - q.a[1] - 2 * q.a[2];
  const double r = c.end.second * l * l - 2 * q.a[2];
  q.a[3] = 10 * p - 4 * s + 0.5 * r;
  q.a[4] = -15 * p + 7 * s - r;
  q.a[5] = 6 * p - 3 * s + 0.5 * r;
  return q;
}

}  // namespace mthrl::guidance
