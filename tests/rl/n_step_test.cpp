#include "mthrl/rl/n_step.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

namespace mthrl::rl {
namespace {

NStep::Item step(int i, double reward, int steps = 1, bool terminated = false) {
  NStep::Item t;
  t.observation = {static_cast<float>(i)};
  t.option = i;
  t.action = {};
  t.reward = reward;
  t.next_observation = {static_cast<float>(i + 1)};
  t.terminated = terminated;
  t.steps = steps;
  return t;
}

TEST(RlNStep, ThreeStepReturnsByHandWithSemiMarkovSteps) {
  NStep nstep(3, 0.5, 1, 0);
  std::vector<NStep::Item> out;
  const auto keep = [&](const NStep::Item& t) { out.push_back(t); };
  nstep.push(step(0, 1.0, 1), keep);
  nstep.push(step(1, 2.0, 2), keep);
  EXPECT_TRUE(out.empty());
  nstep.push(step(2, 4.0, 1), keep);
  ASSERT_EQ(out.size(), 1u);
  // 1 + 0.5^1 * 2 + 0.5^(1+2) * 4
  EXPECT_DOUBLE_EQ(out[0].reward, 1 + 0.5 * 2 + 0.125 * 4);
  EXPECT_EQ(out[0].steps, 4);
  EXPECT_EQ(out[0].observation[0], 0);
  EXPECT_EQ(out[0].next_observation[0], 3);
  EXPECT_EQ(out[0].option, 0);
  // The episode ends: the three pending transitions flush with shorter horizons.
  nstep.push(step(3, 8.0, 1, true), keep);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_DOUBLE_EQ(out[1].reward, 2 + 0.25 * 4 + 0.125 * 8);
  EXPECT_EQ(out[1].steps, 4);
  EXPECT_DOUBLE_EQ(out[2].reward, 4 + 0.5 * 8);
  EXPECT_DOUBLE_EQ(out[3].reward, 8);
  for (int i = 1; i < 4; ++i) {
    EXPECT_TRUE(out[i].terminated);
    EXPECT_EQ(out[i].next_observation[0], 4);
  }
  EXPECT_EQ(nstep.pending(), 0);
}

TEST(RlNStep, OneStepPassesTransitionsThrough) {
  NStep nstep(1, 0.9, 1, 0);
  int emitted = 0;
  nstep.push(step(5, 3.0, 2), [&](const NStep::Item& t) {
    ++emitted;
    EXPECT_EQ(t.reward, 3.0);
    EXPECT_EQ(t.steps, 2);
  });
  EXPECT_EQ(emitted, 1);
}

TEST(RlNStep, StateRoundTripKeepsPendingTransitions) {
  NStep a(3, 0.9, 1, 0), b(3, 0.9, 1, 0);
  const auto ignore = [](const NStep::Item&) {};
  a.push(step(0, 1.0), ignore);
  a.push(step(1, 2.0), ignore);
  std::stringstream stream;
  write_state(a, stream);
  read_state(b, stream, "test");
  double ra = 0, rb = 0;
  a.push(step(2, 3.0), [&](const NStep::Item& t) { ra = t.reward; });
  b.push(step(2, 3.0), [&](const NStep::Item& t) { rb = t.reward; });
  EXPECT_EQ(ra, rb);
  EXPECT_DOUBLE_EQ(ra, 1 + 0.9 * 2 + 0.81 * 3);
}

}  // namespace
}  // namespace mthrl::rl
