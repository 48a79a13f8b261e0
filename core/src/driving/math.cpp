#include "mthrl/driving/math.hpp"

#include <cmath>

namespace mthrl::driving {

double wrap_to_pi(double x) {
  constexpr double kTwoPi = 2 * kPi;
  double m = x + kPi;
  // fmod is exact, so values already in [0, 2 pi) skip it without changing the result.
  if (!(m >= 0 && m < kTwoPi)) {
    m = std::fmod(m, kTwoPi);
    if (m < 0) {
      m += kTwoPi;
    } else if (m == 0) {
      m = 0.0;  // Python gives +0 whatever the sign of the dividend
    }
  }
  return m - kPi;
}

}  // namespace mthrl::driving
