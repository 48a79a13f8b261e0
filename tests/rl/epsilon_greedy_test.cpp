#include "mthrl/rl/epsilon_greedy.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mthrl::rl {
namespace {

TEST(RlEpsilonGreedy, ArgmaxTakesTheFirstOfTies) {
  const std::vector<double> q = {1, 3, 3, 2};
  EXPECT_EQ(argmax(q), 1);
  EXPECT_THROW(argmax(std::vector<double>{}), std::invalid_argument);
}

TEST(RlEpsilonGreedy, ZeroIsGreedyOneIsUniform) {
  const std::vector<double> q = {0, 5, 1};
  Rng rng(1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(epsilon_greedy(q, 0.0, rng), 1);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30'000; ++i) ++counts[epsilon_greedy(q, 1.0, rng)];
  for (int c : counts) EXPECT_NEAR(c, 10'000, 400);
}

TEST(RlEpsilonGreedy, ExploresWithProbabilityEpsilon) {
  const std::vector<double> q = {0, 5};
  Rng rng(2);
  int random_zero = 0;
  const int n = 40'000;
  for (int i = 0; i < n; ++i) random_zero += epsilon_greedy(q, 0.2, rng) == 0;
  EXPECT_NEAR(random_zero, n * 0.1, 300);  // exploring half of the time picks option 0
}

}  // namespace
}  // namespace mthrl::rl
