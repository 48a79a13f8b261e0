#include "mthrl/rl/train_cadence.hpp"

#include <gtest/gtest.h>

namespace mthrl::rl {
namespace {

TEST(RlTrainCadence, WaitsForWarmUpAndABatchThenTrainsEveryN) {
  const TrainCadence c{.start = 10, .every = 2, .gradient_steps = 3};
  EXPECT_EQ(c.due(8, 8, 4), 0);     // warm-up
  EXPECT_EQ(c.due(10, 10, 4), 3);   // started, 10 % 2 == 0
  EXPECT_EQ(c.due(11, 11, 4), 0);   // not a training step
  EXPECT_EQ(c.due(12, 12, 16), 0);  // fewer than one batch stored
  EXPECT_EQ(c.due(16, 16, 16), 3);
}

}  // namespace
}  // namespace mthrl::rl
