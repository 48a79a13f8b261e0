#include "mthrl/rl/target_sync.hpp"

#include <gtest/gtest.h>

namespace mthrl::rl {
namespace {

TEST(RlTargetSync, PolyakEveryUpdateHardEveryPeriod) {
  nn::Parameter online("w", 1, 1), target("w", 1, 1);
  online.value(0, 0) = 1.0f;
  const nn::ParameterList<float> t = {&target}, o = {&online};

  const TargetSync polyak{TargetMode::kPolyak, 0.25, 1000};
  EXPECT_TRUE(polyak.after_update(1, t, o));
  EXPECT_FLOAT_EQ(target.value(0, 0), 0.25f);
  EXPECT_TRUE(polyak.after_update(2, t, o));
  EXPECT_FLOAT_EQ(target.value(0, 0), 0.4375f);

  target.value(0, 0) = 0;
  const TargetSync hard{TargetMode::kHard, 0.25, 3};
  EXPECT_FALSE(hard.after_update(1, t, o));
  EXPECT_FALSE(hard.after_update(2, t, o));
  EXPECT_EQ(target.value(0, 0), 0.0f);
  EXPECT_TRUE(hard.after_update(3, t, o));
  EXPECT_EQ(target.value(0, 0), 1.0f);
}

}  // namespace
}  // namespace mthrl::rl
