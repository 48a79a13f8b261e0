#include "mthrl/rl/rollout_buffer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mthrl::rl {
namespace {

struct Step {
  double reward, value, next_value;
  bool terminated, truncated;
  int steps;
};

// gamma = lambda = 0.5. By hand, with delta = r + gamma^n (1 - d) V' - V:
//   t4 (last, unfinished)  delta = 0 + 0.5 * 2 - 2       = -1      A = -1
//   t3 (steps 2)           delta = 1 + 0.25 * 2 - 3      = -1.5    A = -1.5 + 0.25 * 0.5 * -1 =
//   -1.625 t2 (terminated)        delta = 2 + 0 - 1             =  1      A = 1    (no bootstrap,
//   no sum) t1 (truncated)         delta = 0 + 0.5 * 6 - 4       = -1      A = -1   (bootstrap, no
//   sum) t0                     delta = 1 + 0.5 * 4 - 2       =  1      A = 1 + 0.25 * -1 = 0.75
constexpr std::array<Step, 5> kSteps = {{{1, 2, 4, false, false, 1},
                                         {0, 4, 6, false, true, 1},
                                         {2, 1, 8, true, false, 1},
                                         {1, 3, 2, false, false, 2},
                                         {0, 2, 2, false, false, 1}}};
constexpr std::array<double, 5> kAdvantage = {0.75, -1, 1, -1.625, -1};

RolloutBuffer filled() {
  RolloutBuffer b(2, 1, 8);
  for (int t = 0; t < static_cast<int>(kSteps.size()); ++t) {
    const Step& s = kSteps[t];
    const float f = static_cast<float>(t);
    const std::vector<float> obs = {f, -f}, action = {10 * f};
    b.add(obs, action, -0.1 * t, s.value, s.next_value, s.reward, s.terminated, s.truncated,
          s.steps);
  }
  return b;
}

TEST(RolloutBuffer, GaeMatchesHandComputationWithTerminalAndTruncatedSteps) {
  RolloutBuffer b = filled();
  b.compute_gae(0.5, 0.5);
  for (int t = 0; t < 5; ++t) {
    EXPECT_DOUBLE_EQ(b.advantage(t), kAdvantage[t]) << t;
    EXPECT_DOUBLE_EQ(b.value_target(t), kAdvantage[t] + kSteps[t].value) << t;
  }
}

TEST(RolloutBuffer, LambdaOneGivesDiscountedReturnsMinusValue) {
  RolloutBuffer b(1, 1, 3);
  const std::vector<float> x = {0};
  // V(s'_t) = V(s_{t+1}) within the episode, so the deltas telescope.
  b.add(x, x, 0, 0.5, 0.25, 1, false, false, 1);
  b.add(x, x, 0, 0.25, 0.0, 2, false, false, 1);
  b.add(x, x, 0, 0.0, 10, 4, false, false, 1);  // unfinished: bootstraps from V' = 10
  b.compute_gae(0.9, 1.0);
  const double g2 = 4 + 0.9 * 10, g1 = 2 + 0.9 * g2, g0 = 1 + 0.9 * g1;
  EXPECT_NEAR(b.value_target(0), g0, 1e-5);
  EXPECT_NEAR(b.value_target(1), g1, 1e-5);
  EXPECT_NEAR(b.value_target(2), g2, 1e-5);
  EXPECT_NEAR(b.advantage(0), g0 - 0.5, 1e-5);
}

TEST(RolloutBuffer, GatherCopiesTheRequestedRows) {
  RolloutBuffer b = filled();
  b.compute_gae(0.5, 0.5);
  RolloutBatch batch;
  const std::vector<int> rows = {3, 0};
  b.gather(rows, batch);
  ASSERT_EQ(batch.size(), 2);
  EXPECT_EQ(batch.observation(0, 0), 3.0f);
  EXPECT_EQ(batch.observation(0, 1), -3.0f);
  EXPECT_EQ(batch.action(0, 0), 30.0f);
  EXPECT_FLOAT_EQ(batch.log_prob(0, 0), -0.3f);
  EXPECT_EQ(batch.advantage(0, 0), -1.625f);
  EXPECT_EQ(batch.value_target(0, 0), 1.375f);
  EXPECT_EQ(batch.observation(1, 0), 0.0f);
  EXPECT_EQ(batch.advantage(1, 0), 0.75f);
  const std::vector<int> bad = {5};
  EXPECT_THROW(b.gather(bad, batch), std::out_of_range);
}

TEST(RolloutBuffer, RejectsWrongSizesAndOverflow) {
  EXPECT_THROW(RolloutBuffer(0, 1, 1), std::invalid_argument);
  RolloutBuffer b(2, 1, 1);
  const std::vector<float> obs = {1, 2}, action = {0}, wrong = {1};
  EXPECT_THROW(b.add(wrong, action, 0, 0, 0, 0, false, false, 1), std::invalid_argument);
  EXPECT_THROW(b.add(obs, action, 0, 0, 0, 0, false, false, 0), std::invalid_argument);
  b.add(obs, action, 0, 0, 0, 0, false, false, 1);
  EXPECT_TRUE(b.full());
  EXPECT_THROW(b.add(obs, action, 0, 0, 0, 0, false, false, 1), std::logic_error);
  b.clear();
  EXPECT_EQ(b.size(), 0);
}

TEST(RolloutBuffer, SaveLoadRoundTripsAPartialRollout) {
  RolloutBuffer a = filled();
  a.compute_gae(0.5, 0.5);
  std::stringstream stream;
  write_state(a, stream);
  const std::string saved = stream.str();
  RolloutBuffer b(2, 1, 8);
  read_state(b, stream, "test");
  ASSERT_EQ(b.size(), 5);
  RolloutBatch x, y;
  const std::vector<int> rows = {0, 1, 2, 3, 4};
  a.gather(rows, x);
  b.gather(rows, y);
  EXPECT_TRUE(x.observation == y.observation && x.action == y.action && x.log_prob == y.log_prob &&
              x.advantage == y.advantage);
  RolloutBuffer other(2, 1, 4);
  std::stringstream again(saved);
  EXPECT_THROW(read_state(other, again, "test"), nn::ArchiveError);
}

}  // namespace
}  // namespace mthrl::rl
