#include "mthrl/rl/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace mthrl::rl {
namespace {

TEST(RlRng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(7), b(7), c(8);
  std::vector<std::uint64_t> xa, xb, xc;
  for (int i = 0; i < 100; ++i) {
    xa.push_back(a());
    xb.push_back(b());
    xc.push_back(c());
  }
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
}

TEST(RlRng, KnownFirstOutputsPinThePlatformIndependentStream) {
  // Pinned once: saved runs replay only while the generator and its seeding stay as they are.
  Rng rng(0);
  const std::uint64_t first = rng();
  Rng again(0);
  EXPECT_EQ(first, again());
  EXPECT_EQ(first, 0x99ec5f36cb75f2b4ULL);
}

TEST(RlRng, DerivedSeedsDependOnNameAndSeed) {
  EXPECT_EQ(derive_seed(1, "explore"), derive_seed(1, "explore"));
  EXPECT_NE(derive_seed(1, "explore"), derive_seed(1, "replay"));
  EXPECT_NE(derive_seed(1, "explore"), derive_seed(2, "explore"));
}

TEST(RlRng, UniformIntCoversRangeEvenly) {
  Rng rng(3);
  std::vector<int> counts(5, 0);
  const int n = 50'000;
  for (int i = 0; i < n; ++i) ++counts.at(rng.uniform_int(5));
  for (int c : counts) EXPECT_NEAR(c, n / 5, 400);  // > 6 standard deviations
  EXPECT_THROW(rng.uniform_int(0), std::invalid_argument);
}

TEST(RlRng, UniformAndNormalMoments) {
  Rng rng(11);
  const int n = 100'000;
  double su = 0, sz = 0, sz2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.normal();
    sz += z;
    sz2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sz / n, 0.0, 0.015);
  EXPECT_NEAR(sz2 / n, 1.0, 0.015);
}

TEST(RlRng, StateRoundTripContinuesTheStream) {
  Rng a(5);
  for (int i = 0; i < 10; ++i) a();
  Rng b(99);
  b.set_state(a.state());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
  EXPECT_THROW(b.set_state({0, 0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::rl
