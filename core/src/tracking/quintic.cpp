#include "mthrl/tracking/quintic.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace mthrl::tracking {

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

namespace {

// The 6x6 system in u is the same for every path; it is factorised once.
const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>>& system() {
  static const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu = [] {
    // Rows: y, dy/du, d2y/du2 at u = 0, then at u = 1.
    Eigen::Matrix<double, 6, 6> m;
    m << 1, 0, 0, 0, 0, 0,  //
        0, 1, 0, 0, 0, 0,   //
        0, 0, 2, 0, 0, 0,   //
        1, 1, 1, 1, 1, 1,   //
        0, 1, 2, 3, 4, 5,   //
        0, 0, 2, 6, 12, 20;
    return m.partialPivLu();
  }();
  return lu;
}

}  // namespace

Quintic solve_quintic(const QuinticConditions& c) {
  const double values[] = {c.length, c.start.y,   c.start.slope, c.start.second,
                           c.end.y,  c.end.slope, c.end.second};
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("solve_quintic: non-finite condition");
  }
  if (c.length <= 0) throw std::invalid_argument("solve_quintic: length must be > 0");

  const double l = c.length;
  Eigen::Matrix<double, 6, 1> b;
  b << c.start.y, c.start.slope * l, c.start.second * l * l, c.end.y, c.end.slope * l,
      c.end.second * l * l;
  const Eigen::Matrix<double, 6, 1> coeffs = system().solve(b);

  Quintic q;
  q.length = l;
  for (int i = 0; i < 6; ++i) q.a[i] = coeffs[i];
  return q;
}

}  // namespace mthrl::tracking
