#pragma once
// Quintic paths y(x) on [0, L]: the polynomial of the paper's path points (Sec. IV-A) and its
// closed-form boundary-value solution.
//
// A Quintic is stored in the normalised variable u = x / L, y = sum_m a[m] u^m, which keeps the
// 6x6 system well conditioned for any length (x^5 of a 100 m path would be 1e10). Derivatives
// with respect to x follow from dy/dx = (dy/du) / L and d2y/dx2 = (d2y/du2) / L^2.
//
//   mthrl::guidance::QuinticConditions c{.length = 80, .end = {.y = 4}};
//   mthrl::guidance::Quintic q = mthrl::guidance::solve_quintic(c);
//   double y = q.y(40.0);  // 2.0: the lane change is half done

#include <array>

#include "mthrl/export.hpp"

namespace mthrl::guidance {

// y, dy/dx and d2y/dx2 at one end of the path.
struct EndState {
  double y = 0;
  double slope = 0;
  double second = 0;
};

struct QuinticConditions {
  double length = 1;  // L > 0 [m]
  EndState start;     // at x = 0
  EndState end;       // at x = L
};

// y, dy/du and d2y/du2 of sum_m a[m] u^m. Templated so that Ceres' Jets can use them.
template <class T>
T quintic_u0(const T* a, const T& u) {
  return a[0] + u * (a[1] + u * (a[2] + u * (a[3] + u * (a[4] + u * a[5]))));
}
template <class T>
T quintic_u1(const T* a, const T& u) {
  return a[1] + u * (2.0 * a[2] + u * (3.0 * a[3] + u * (4.0 * a[4] + u * 5.0 * a[5])));
}
template <class T>
T quintic_u2(const T* a, const T& u) {
  return 2.0 * a[2] + u * (6.0 * a[3] + u * (12.0 * a[4] + u * 20.0 * a[5]));
}

struct MTHRL_API Quintic {
  double length = 1;
  std::array<double, 6> a{};  // coefficients in u = x / length

  double y(double x) const;
  double slope(double x) const;   // dy/dx
  double second(double x) const;  // d2y/dx2
  double curvature(double x) const;
  EndState state(double x) const;
};

// The unique quintic meeting `c` (six linear conditions): the 6x6 system in u solved in closed
// form, about 30 flops (the tests check it against a pivoted LU of the system).
// Throws std::invalid_argument unless c.length > 0 and every condition is finite.
MTHRL_API Quintic solve_quintic(const QuinticConditions& c);

}  // namespace mthrl::guidance
