#pragma once
// atan() written without branches, so that a loop over many slopes (the headings of a sampled
// path, path_guidance.hpp) vectorises; std::atan is a call per value.
//
// Method: atan(x) = sign(x) atan(|x|); for |x| > 1, atan(|x|) = pi/2 - atan(1/|x|); for
// z in (tan(pi/12), 1], atan(z) = pi/6 + atan((sqrt(3) z - 1) / (z + sqrt(3))). What is left has
// |w| <= tan(pi/12) = 0.268, where the Taylor series w - w^3/3 + ... - w^23/23 is cut off after
// a term below 2e-16. Accuracy: |fast_atan(x) - std::atan(x)| <= 1e-15 for every x, infinities
// included, and the relative error is below 1e-15 for |x| < 1e-3 (tests: guidance_tracking_test,
// GuidanceFastAtan). NaN gives NaN.

#include <cmath>

namespace mthrl::guidance {

inline double fast_atan(double x) {
  constexpr double kTanPi12 = 0.2679491924311228;  // 2 - sqrt(3)
  constexpr double kSqrt3 = 1.7320508075688772;
  constexpr double kPi6 = 0.5235987755982988;
  constexpr double kPi2 = 1.5707963267948966;
  const double a = std::abs(x);
  const bool big = a > 1.0;
  const double z = big ? 1.0 / a : a;
  const bool mid = z > kTanPi12;
  const double w = mid ? (z * kSqrt3 - 1.0) / (z + kSqrt3) : z;
  const double w2 = w * w;
  // Horner in w^2 of sum_k (-1)^k w^(2k) / (2k + 1), k = 0..11.
  double p = -1.0 / 23;
  p = p * w2 + 1.0 / 21;
  p = p * w2 - 1.0 / 19;
  p = p * w2 + 1.0 / 17;
  p = p * w2 - 1.0 / 15;
  p = p * w2 + 1.0 / 13;
  p = p * w2 - 1.0 / 11;
  p = p * w2 + 1.0 / 9;
  p = p * w2 - 1.0 / 7;
  p = p * w2 + 1.0 / 5;
  p = p * w2 - 1.0 / 3;
  p = p * w2 + 1.0;
  double r = w * p;
  r = mid ? r + kPi6 : r;
  r = big ? kPi2 - r : r;
  return std::copysign(r, x);
}

}  // namespace mthrl::guidance
