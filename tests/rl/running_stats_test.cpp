#include "mthrl/rl/running_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace mthrl::rl {
namespace {

TEST(RlRunningMeanStd, MatchesTwoPassStatisticsWhateverTheBatching) {
  const std::vector<float> xs = {1, 4, 2, 8, 5, 7, -3, 0.5};
  double mean = 0;
  for (float x : xs) mean += x;
  mean /= xs.size();
  double var = 0;
  for (float x : xs) var += (x - mean) * (x - mean);
  var /= xs.size();

  RunningMeanStd one_by_one(1);
  for (float x : xs) one_by_one.update(std::vector<float>{x});
  RunningMeanStd batched(1);
  batched.update_batch(nn::ConstMatrixMap<float>(xs.data(), 3, 1));
  batched.update_batch(nn::ConstMatrixMap<float>(xs.data() + 3, 5, 1));
  for (const RunningMeanStd* s : {&one_by_one, &batched}) {
    EXPECT_EQ(s->count(), 8);
    EXPECT_NEAR(s->mean()[0], mean, 1e-12);
    EXPECT_NEAR(s->variance()[0], var, 1e-12);
  }
  std::vector<float> z(1);
  batched.normalize(std::vector<float>{8}, z, 0);
  EXPECT_NEAR(z[0], (8 - mean) / std::sqrt(var + 1e-8), 1e-5);
  batched.normalize(std::vector<float>{1000}, z, 5);
  EXPECT_EQ(z[0], 5.0f);
}

TEST(RlRunningMeanStd, StateRoundTrip) {
  RunningMeanStd a(2), b(2);
  a.update(std::vector<float>{1, 2});
  a.update(std::vector<float>{3, -2});
  std::stringstream stream;
  write_state(a, stream);
  read_state(b, stream, "test");
  EXPECT_EQ(b.count(), 2);
  EXPECT_EQ(a.mean(), b.mean());
  EXPECT_EQ(a.variance(), b.variance());
}

}  // namespace
}  // namespace mthrl::rl
