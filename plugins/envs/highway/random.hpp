#pragma once
// The env's own random stream: a std::mt19937_64 seeded per episode, with distributions defined
// here (not by the standard library, whose distributions differ between implementations) so an
// episode seed gives the same episode on every platform.

#include <cstdint>
#include <random>

namespace highway {

class Random {
 public:
  explicit Random(std::uint64_t seed = 0) : engine_(seed) {}
  void seed(std::uint64_t seed) { engine_.seed(seed); }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n >= 1.
  int index(int n) {
    const int i = static_cast<int>(uniform() * n);
    return i < n ? i : n - 1;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace highway
