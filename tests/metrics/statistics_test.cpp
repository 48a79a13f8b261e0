// Mean and population std over episodes, and pooled versus per-seed statistics, on known numbers.

#include "mthrl/metrics/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace mthrl::metrics {
namespace {

EpisodeSummary with_tr(double tr) { return {.tr = tr, .steps = 10}; }

TEST(MeanStdTest, PopulationStandardDeviation) {
  const std::vector<double> v = {1, 2, 3, 4};
  const MeanStd s = mean_std(v);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));  // sum of squared deviations 5, over n = 4
  EXPECT_EQ(s.count, 4);
}

TEST(MeanStdTest, OneValueHasNoSpreadAndNoValuesIsAnError) {
  const std::vector<double> one = {7.5};
  EXPECT_DOUBLE_EQ(mean_std(one).std, 0.0);
  EXPECT_DOUBLE_EQ(mean_std(one).mean, 7.5);
  EXPECT_THROW(mean_std(std::vector<double>{}), std::invalid_argument);
}

TEST(MeanStdTest, LargeOffsetDoesNotCancel) {
  const std::vector<double> v = {1e9 + 1, 1e9 + 3};
  EXPECT_DOUBLE_EQ(mean_std(v).std, 1.0);
}

TEST(SummarizeTest, EveryColumnOverTheEpisodes) {
  const std::vector<EpisodeSummary> episodes = {
      {.tr = 80,
       .ds = 12,
       .tlc = 6,
       .as = 0.01,
       .aa = 0.3,
       .cdd = 0.05,
       .cr_step = 0,
       .cr_episode = 0,
       .ttc_c = 9,
       .ttc_t = 10,
       .tr_train = 70,
       .steps = 1000,
       .time_s = 100},
      {.tr = 60,
       .ds = 8,
       .tlc = 2,
       .as = 0.03,
       .aa = 0.5,
       .cdd = 0.15,
       .cr_step = 0.002,
       .cr_episode = 1,
       .ttc_c = 7,
       .ttc_t = 6,
       .tr_train = 50,
       .steps = 500,
       .time_s = 50},
  };
  const SummaryStats s = summarize(episodes);
  EXPECT_EQ(s.count(), 2);
  EXPECT_DOUBLE_EQ(s[Metric::kTR].mean, 70);
  EXPECT_DOUBLE_EQ(s[Metric::kTR].std, 10);
  EXPECT_DOUBLE_EQ(s[Metric::kDS].std, 2);
  EXPECT_DOUBLE_EQ(s[Metric::kTLC].mean, 4);
  EXPECT_DOUBLE_EQ(s[Metric::kAS].mean, 0.02);
  EXPECT_DOUBLE_EQ(s[Metric::kAA].std, 0.1);
  EXPECT_DOUBLE_EQ(s[Metric::kCDD].mean, 0.1);
  EXPECT_DOUBLE_EQ(s[Metric::kCRStep].mean, 0.001);
  EXPECT_DOUBLE_EQ(s[Metric::kCREpisode].mean, 0.5);
  EXPECT_DOUBLE_EQ(s[Metric::kCREpisode].std, 0.5);
  EXPECT_DOUBLE_EQ(s[Metric::kTTCC].mean, 8);
  EXPECT_DOUBLE_EQ(s[Metric::kTTCT].std, 2);
  EXPECT_DOUBLE_EQ(s[Metric::kTRTrain].mean, 60);
  EXPECT_DOUBLE_EQ(s[Metric::kSteps].mean, 750);
  EXPECT_DOUBLE_EQ(s[Metric::kTimeS].std, 25);
  EXPECT_THROW(summarize(std::vector<EpisodeSummary>{}), std::invalid_argument);
}

TEST(PoolSeedsTest, PooledEpisodesAgainstTheSpreadOfTheSeedMeans) {
  // Seed A: TR 1, 3 (mean 2); seed B: TR 5, 7, 9 (mean 7).
  const std::vector<std::vector<EpisodeSummary>> per_seed = {{with_tr(1), with_tr(3)},
                                                             {with_tr(5), with_tr(7), with_tr(9)}};
  const PooledSummary p = pool_seeds(per_seed);
  // Pooled: 1, 3, 5, 7, 9: mean 5, squared deviations 16 + 4 + 0 + 4 + 16 = 40 over 5.
  EXPECT_EQ(p.pooled.count(), 5);
  EXPECT_DOUBLE_EQ(p.pooled[Metric::kTR].mean, 5);
  EXPECT_DOUBLE_EQ(p.pooled[Metric::kTR].std, std::sqrt(8.0));
  // Seed means 2 and 7: their mean 4.5 (not the pooled 5: the seeds differ in size), spread 2.5.
  EXPECT_EQ(p.seed_means.count(), 2);
  EXPECT_DOUBLE_EQ(p.seed_means[Metric::kTR].mean, 4.5);
  EXPECT_DOUBLE_EQ(p.seed_means[Metric::kTR].std, 2.5);
  EXPECT_DOUBLE_EQ(p.seed_means[Metric::kSteps].std, 0);
}

TEST(PoolSeedsTest, NoSeedOrAnEmptySeedIsAnError) {
  EXPECT_THROW(pool_seeds(std::vector<std::vector<EpisodeSummary>>{}), std::invalid_argument);
  const std::vector<std::vector<EpisodeSummary>> per_seed = {{with_tr(1)}, {}};
  try {
    pool_seeds(per_seed);
    FAIL() << "an empty seed group was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "metrics: seed group 1 has no episodes");
  }
}

}  // namespace
}  // namespace mthrl::metrics
