#include "mthrl/rl/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>
#include <vector>

namespace mthrl::rl {
namespace {

// Transition i: observation {i, -i}, action {10 i}, reward i / 2, next {i + 1, -i - 1},
// terminated when i is odd, steps 1 + i % 3, option i % 4.
void add_numbered(ReplayBuffer& buffer, int i) {
  const float f = static_cast<float>(i);
  const std::vector<float> s = {f, -f}, a = {10 * f}, next = {f + 1, -f - 1};
  buffer.add(s, i % 4, a, f / 2, next, i % 2 == 1, 1 + i % 3);
}

void expect_numbered_row(const ReplayBatch& b, int row) {
  const int i = static_cast<int>(b.observation(row, 0));
  EXPECT_EQ(b.observation(row, 1), -i);
  EXPECT_EQ(b.action(row, 0), 10 * i);
  EXPECT_EQ(b.next_observation(row, 0), i + 1);
  EXPECT_EQ(b.next_observation(row, 1), -i - 1);
  EXPECT_EQ(b.reward(row, 0), i / 2.0f);
  EXPECT_EQ(b.terminated(row, 0), i % 2 == 1 ? 1.0f : 0.0f);
  EXPECT_EQ(b.steps(row, 0), 1 + i % 3);
  EXPECT_EQ(b.option(row), i % 4);
}

TEST(RlReplayBuffer, SamplesKeepEveryFieldOfATransitionTogether) {
  ReplayBuffer buffer(2, 1, 100);
  for (int i = 0; i < 50; ++i) add_numbered(buffer, i);
  EXPECT_EQ(buffer.size(), 50);
  Rng rng(1);
  ReplayBatch batch;
  buffer.sample(64, rng, batch);
  ASSERT_EQ(batch.size(), 64);
  for (int r = 0; r < 64; ++r) expect_numbered_row(batch, r);
}

TEST(RlReplayBuffer, FullBufferOverwritesTheOldest) {
  ReplayBuffer buffer(2, 1, 10);
  for (int i = 0; i < 25; ++i) add_numbered(buffer, i);
  EXPECT_EQ(buffer.size(), 10);
  Rng rng(2);
  ReplayBatch batch;
  buffer.sample(2000, rng, batch);
  std::set<int> seen;
  for (int r = 0; r < batch.size(); ++r) seen.insert(static_cast<int>(batch.observation(r, 0)));
  EXPECT_EQ(seen, (std::set<int>{15, 16, 17, 18, 19, 20, 21, 22, 23, 24}));
}

TEST(RlReplayBuffer, BootstrapDiscountIsGammaToTheStepsUnlessTerminal) {
  ReplayBuffer buffer(2, 1, 4);
  add_numbered(buffer, 2);  // steps 3, not terminal
  add_numbered(buffer, 1);  // terminal
  Rng rng(3);
  ReplayBatch batch;
  buffer.sample(50, rng, batch);
  nn::Matrix discount;
  batch.bootstrap_discount(0.9, discount);
  for (int r = 0; r < batch.size(); ++r) {
    const float expected = batch.observation(r, 0) == 2 ? static_cast<float>(0.9 * 0.9 * 0.9) : 0;
    EXPECT_EQ(discount(r, 0), expected);
  }
}

TEST(RlReplayBuffer, RejectsBadShapesAndEmptySampling) {
  EXPECT_THROW(ReplayBuffer(0, 1, 10), std::invalid_argument);
  ReplayBuffer buffer(2, 1, 10);
  Rng rng(0);
  ReplayBatch batch;
  EXPECT_THROW(buffer.sample(1, rng, batch), std::logic_error);
  const std::vector<float> s = {1, 2}, a = {1, 2}, ok = {1};
  EXPECT_THROW(buffer.add(s, 0, a, 0, s, false, 1), std::invalid_argument);
  EXPECT_THROW(buffer.add(s, 0, ok, 0, s, false, 0), std::invalid_argument);
}

TEST(RlReplayBuffer, StateRoundTripGivesTheSameSamples) {
  ReplayBuffer buffer(2, 1, 8);
  for (int i = 0; i < 13; ++i) add_numbered(buffer, i);
  std::stringstream stream;
  write_state(buffer, stream);
  const std::string saved = stream.str();
  ReplayBuffer restored(2, 1, 8);
  read_state(restored, stream, "test");
  add_numbered(buffer, 13);  // both continue from the same write position
  add_numbered(restored, 13);
  Rng r1(5), r2(5);
  ReplayBatch b1, b2;
  buffer.sample(100, r1, b1);
  restored.sample(100, r2, b2);
  EXPECT_EQ(b1.observation, b2.observation);
  EXPECT_EQ(b1.option, b2.option);
  EXPECT_EQ(b1.steps, b2.steps);

  ReplayBuffer smaller(2, 1, 4);
  std::stringstream again(saved);
  EXPECT_THROW(read_state(smaller, again, "test"), nn::ArchiveError);
}

}  // namespace
}  // namespace mthrl::rl
