#pragma once
// Small numeric helpers shared by the driving models, defined exactly as highway-env defines them
// so that ports of its controllers stay bit-compatible.

#include "mthrl/export.hpp"

namespace mthrl::driving {

inline constexpr double kPi = 3.14159265358979323846;

// x when |x| > eps, otherwise +eps or -eps with the sign of x (zero counts as positive). Used to
// keep divisions by speeds and gaps finite.
inline double not_zero(double x, double eps = 1e-2) {
  if (x > eps || x < -eps) return x;
  return x >= 0 ? eps : -eps;
}

// Wraps an angle to [-pi, pi): ((x + pi) mod 2 pi) - pi, with the modulo taking the sign of the
// divisor (Python semantics).
MTHRL_API double wrap_to_pi(double x);

// Clamps x to [lo, hi].
inline double clip(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

// Linear map of v from [x0, x1] to [y0, y1]: y0 + (v - x0) (y1 - y0) / (x1 - x0).
inline double lmap(double v, double x0, double x1, double y0, double y1) {
  return y0 + (v - x0) * (y1 - y0) / (x1 - x0);
}

}  // namespace mthrl::driving
