#include "mthrl/rl/noise.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mthrl::rl {
namespace {

TEST(RlNoise, GaussianAddsSigmaTimesTheStreamsNormals) {
  std::vector<double> x = {1.0, 2.0, 3.0};
  Rng rng(4), reference(4);
  add_gaussian(x, 0.5, rng);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(x[i], (i + 1) + 0.5 * reference.normal());
  std::vector<double> y = {1.0};
  const auto before = rng.state();
  add_gaussian(y, 0.0, rng);  // sigma 0: no draw
  EXPECT_EQ(rng.state(), before);
  EXPECT_EQ(y[0], 1.0);
}

TEST(RlNoise, ClipPerElementAndScalar) {
  std::vector<double> x = {-3, 0.5, 9};
  const std::vector<double> lo = {-1, 0, 0}, hi = {1, 1, 2};
  clip(x, lo, hi);
  EXPECT_EQ(x, (std::vector<double>{-1, 0.5, 2}));
  clip(x, 0.0, 1.0);
  EXPECT_EQ(x, (std::vector<double>{0, 0.5, 1}));
  const std::vector<double> short_lo = {0};
  EXPECT_THROW(clip(x, short_lo, hi), std::invalid_argument);
}

TEST(RlNoise, ClippedNormalStaysWithinLimit) {
  Rng rng(9);
  int at_limit = 0;
  for (int i = 0; i < 10'000; ++i) {
    const double e = clipped_normal(rng, 1.0, 0.5);
    ASSERT_LE(std::abs(e), 0.5);
    at_limit += std::abs(e) == 0.5;
  }
  EXPECT_GT(at_limit, 5000);  // P(|N(0,1)| > 0.5) = 0.617
}

}  // namespace
}  // namespace mthrl::rl
