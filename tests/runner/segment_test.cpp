#include "mthrl/runner/segment.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mthrl::runner {
namespace {

TEST(SegmentReward, IsTheMeanOfTheLowLevelRewards) {
  EXPECT_DOUBLE_EQ(segment_reward(3.0, 4, false, -10), 0.75);
  EXPECT_DOUBLE_EQ(segment_reward(-2.0, 1, false, -10), -2.0);
}

TEST(SegmentReward, IsRVioOnAViolation) {
  EXPECT_DOUBLE_EQ(segment_reward(3.0, 4, true, -10), -10);
  EXPECT_DOUBLE_EQ(segment_reward(3.0, 4, true, -7.5), -7.5);
}

TEST(SegmentReward, NeedsAStep) {
  EXPECT_THROW(segment_reward(0, 0, false, -10), std::invalid_argument);
}

TEST(SegmentEnds, AfterNMaxStepsAndNotBefore) {
  for (int i = 1; i < 10; ++i) EXPECT_FALSE(segment_ends({.steps = i, .n_max = 10})) << i;
  EXPECT_TRUE(segment_ends({.steps = 10, .n_max = 10}));
  EXPECT_TRUE(segment_ends({.steps = 1, .n_max = 1}));  // a decision every step
}

TEST(SegmentEnds, OnAViolationTheEpisodesEndOrTheSafetyTermination) {
  EXPECT_TRUE(segment_ends({.violation = true, .steps = 2, .n_max = 10}));
  EXPECT_TRUE(segment_ends({.episode_over = true, .steps = 2, .n_max = 10}));
  EXPECT_TRUE(segment_ends({.safety_termination = true, .steps = 2, .n_max = 10}));
}

}  // namespace
}  // namespace mthrl::runner
