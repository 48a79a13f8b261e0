#include "mthrl/rl/experience.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

namespace mthrl::rl {
namespace {

TEST(RlExperience, TwoStepReturnsReachTheBufferAndStateRoundTrips) {
  Experience a(1, 1, 16, 2, 0.5, 7), b(1, 1, 16, 2, 0.5, 99);
  std::vector<float> s0 = {0}, s1 = {1}, s2 = {2}, act = {0.25f};
  Transition t0, t1;
  t0.observation = s0;
  t0.action.option = 1;
  t0.reward = 1.0;
  t0.next_observation = s1;
  t1.observation = s1;
  t1.action.option = 0;
  t1.reward = 2.0;
  t1.next_observation = s2;
  t1.terminated = true;
  a.add(t0, act);
  EXPECT_EQ(a.stored(), 0);  // waiting for its second step
  std::stringstream stream;
  write_state(a, stream);
  read_state(b, stream, "test");
  a.add(t1, act);
  b.add(t1, act);
  EXPECT_EQ(a.observed(), 2);
  EXPECT_EQ(a.stored(), 2);
  ReplayBatch ba, bb;
  a.sample(32, ba);
  b.sample(32, bb);
  EXPECT_EQ(ba.reward, bb.reward);
  for (int i = 0; i < ba.size(); ++i) {
    const bool first = ba.observation(i, 0) == 0;
    EXPECT_EQ(ba.reward(i, 0), first ? 1.0f + 0.5f * 2.0f : 2.0f);
    EXPECT_EQ(ba.steps(i, 0), first ? 2 : 1);
    EXPECT_EQ(ba.option(i), first ? 1 : 0);
    EXPECT_EQ(ba.terminated(i, 0), 1.0f);
    EXPECT_EQ(ba.action(i, 0), 0.25f);
  }
  const std::vector<float> wrong = {1, 2};
  EXPECT_THROW(a.add(t0, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::rl
