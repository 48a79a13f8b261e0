// distributions.csv: the bins of Figs. 4-6, exact pooling of runs, Fig. 6's boxes from the bins,
// and damaged files refused with the file and the line.

#include "mthrl/metrics/step_distributions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_paths.hpp"

namespace mthrl::metrics {
namespace {

using Joint = StepDistributions::Joint;
using Ttc = StepDistributions::Ttc;
using ::testing::HasSubstr;

StepSample sample(double speed, double acceleration, double ttc_current, double ttc_target) {
  StepSample s;
  s.speed = speed;
  s.acceleration = acceleration;
  s.steering = -0.01;
  s.centre_offset = -0.33;  // CDD 0.33
  s.ttc_current = ttc_current;
  s.ttc_target = ttc_target;
  return s;
}

TEST(StepDistributionsTest, BinsEachStepOnceInEveryFigureWithOutliersAtTheEdges) {
  StepDistributions d;
  d.add(sample(20.5, 0.1, 3.0, 10.0));  // speed bin 20, acceleration bin 20
  d.add(sample(55, -9, 12, 0.004));     // beyond the ranges: edge bins, the TTC cap
  ASSERT_EQ(d.steps(), 2);
  EXPECT_DOUBLE_EQ(d.percent(Joint::kAccelerationSpeed, 20, 20), 50);
  EXPECT_DOUBLE_EQ(d.percent(Joint::kAccelerationSpeed, 39, 0), 50);
  EXPECT_DOUBLE_EQ(d.percent(Joint::kSteeringCdd, 6, 19), 100);  // CDD 0.33, -0.01 rad
  const auto [speed, acceleration] = StepDistributions::axes(Joint::kAccelerationSpeed);
  EXPECT_STREQ(speed.column, "speed");
  EXPECT_DOUBLE_EQ(speed.centre(20), 20.5);
  EXPECT_NEAR(acceleration.centre(20), 0.075, 1e-12);
}

TEST(StepDistributionsTest, BoxesAreQuartilesWithWhiskersWithinOneAndAHalfBoxes) {
  StepDistributions d;
  for (double ttc : {1.0, 2.0, 3.0, 4.0, 5.0, 10.0, 10.0, 10.0, 10.0}) d.add(sample(20, 0, ttc, 2));
  const TtcBox current = d.box(Ttc::kCurrent);
  EXPECT_DOUBLE_EQ(current.q1, 3.005);  // ranks 2, 4, 6 of 0..8: the bins' centres
  EXPECT_DOUBLE_EQ(current.median, 5.005);
  EXPECT_DOUBLE_EQ(current.q3, 10);              // the cap is its own bin, at 10 s exactly
  EXPECT_DOUBLE_EQ(current.whisker_low, 1.005);  // within 3.005 - 1.5 x 6.995
  EXPECT_DOUBLE_EQ(current.whisker_high, 10);
  const TtcBox target = d.box(Ttc::kTarget);
  EXPECT_DOUBLE_EQ(target.whisker_low, 2.005);
  EXPECT_DOUBLE_EQ(target.whisker_high, 2.005);
  EXPECT_THROW(StepDistributions().box(Ttc::kTarget), std::logic_error);
}

TEST(StepDistributionsTest, TheBoxBelowTheCapLeavesOutTheStepsWithoutAClosingNeighbour) {
  StepDistributions d;
  for (double ttc : {1.0, 2.0, 3.0, 4.0, 5.0, 10.0, 10.0, 10.0, 12.0}) d.add(sample(20, 0, ttc, 2));
  const std::optional<TtcBox> current = d.box_below_cap(Ttc::kCurrent);
  ASSERT_TRUE(current.has_value());
  EXPECT_DOUBLE_EQ(current->q1, 2.005);  // ranks 1, 2, 3 of the 5 below the cap
  EXPECT_DOUBLE_EQ(current->median, 3.005);
  EXPECT_DOUBLE_EQ(current->q3, 4.005);
  EXPECT_DOUBLE_EQ(current->whisker_low, 1.005);
  EXPECT_DOUBLE_EQ(current->whisker_high, 5.005);
  EXPECT_DOUBLE_EQ(d.percent_below_cap(Ttc::kCurrent), 100.0 * 5 / 9);
  EXPECT_DOUBLE_EQ(d.percent_below_cap(Ttc::kTarget), 100);
  EXPECT_DOUBLE_EQ(d.box_below_cap(Ttc::kTarget)->median, 2.005);

  StepDistributions open_road;
  open_road.add(sample(20, 0, 10, 30));
  EXPECT_FALSE(open_road.box_below_cap(Ttc::kCurrent).has_value());
  EXPECT_DOUBLE_EQ(open_road.percent_below_cap(Ttc::kTarget), 0);
  EXPECT_FALSE(StepDistributions().box_below_cap(Ttc::kCurrent).has_value());
  EXPECT_DOUBLE_EQ(StepDistributions().percent_below_cap(Ttc::kCurrent), 0);
}

TEST(StepDistributionsTest, ChecksForGamingTheRewardCountSlowStepsAndHeadingExtremes) {
  StepDistributions d;
  for (int i = 0; i < 10; ++i) {
    StepSample s = sample(i < 3 ? 4.5 : 20, 0, 10, 10);  // 3 of 10 steps below 5 m/s
    s.heading = i == 9 ? -0.8 : 0.01 * i;                // |heading| up to 0.08 rad, once 0.8
    d.add(s);
  }
  EXPECT_DOUBLE_EQ(d.percent_slower_than(5), 30);
  EXPECT_DOUBLE_EQ(d.percent_slower_than(4), 0);
  EXPECT_DOUBLE_EQ(d.max_abs_heading_deg(), 46);         // 0.8 rad = 45.8 degrees: bin [45, 46)
  EXPECT_DOUBLE_EQ(d.abs_heading_quantile_deg(0.5), 3);  // 0.04 rad = 2.3 degrees
  StepDistributions spinning;
  StepSample s = sample(20, 0, 10, 10);
  s.heading = 3.0;  // beyond the range: the edge bin, 90 degrees or more
  spinning.add(s);
  EXPECT_DOUBLE_EQ(spinning.max_abs_heading_deg(), 90);
  EXPECT_DOUBLE_EQ(StepDistributions().max_abs_heading_deg(), 0);
}

TEST(StepDistributionsTest, TheFileRoundTripsAndPoolsRunsExactly) {
  StepDistributions a, b;
  for (int i = 0; i < 50; ++i) {
    StepSample s = sample(i * 0.7, i * 0.1 - 2, i * 0.2, 10 - i * 0.1);
    s.heading = 0.02 * i - 0.5;
    a.add(s);
  }
  for (int i = 0; i < 30; ++i) b.add(sample(25 - i * 0.3, 1 - i * 0.05, 9.99, i * 0.33));
  const auto dir = testing::scratch_dir("distributions");
  a.write_csv(dir / "a.csv");
  b.write_csv(dir / "b.csv");
  StepDistributions pooled = StepDistributions::read_csv(dir / "a.csv");
  pooled.merge(StepDistributions::read_csv(dir / "b.csv"));
  StepDistributions direct = a;
  direct.merge(b);
  ASSERT_EQ(pooled.steps(), 80);
  for (const Joint joint : {Joint::kAccelerationSpeed, Joint::kSteeringCdd}) {
    for (int x = 0; x < StepDistributions::kJointBins; ++x) {
      for (int y = 0; y < StepDistributions::kJointBins; ++y) {
        ASSERT_EQ(pooled.percent(joint, x, y), direct.percent(joint, x, y)) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(pooled.box(Ttc::kTarget).median, direct.box(Ttc::kTarget).median);
  EXPECT_EQ(pooled.box(Ttc::kCurrent).q1, direct.box(Ttc::kCurrent).q1);
  EXPECT_EQ(pooled.abs_heading_quantile_deg(0.9), direct.abs_heading_quantile_deg(0.9));
}

TEST(StepDistributionsTest, ADamagedFileIsRefusedWithItsLine) {
  const auto dir = testing::scratch_dir("distributions");
  const auto refused = [&](const std::string& text) {
    const auto path = testing::write_file(dir / "d.csv", text);
    try {
      StepDistributions::read_csv(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string header = "figure,x_bin,y_bin,count\n";
  EXPECT_THAT(refused(header + "4,1,2,3\n7,0,0,1\n"),
              HasSubstr("d.csv:3: no bin (0, 0) in figure 7"));
  EXPECT_THAT(refused(header + "6,0,1001,1\n"), HasSubstr("d.csv:2: no bin (0, 1001) in figure 6"));
  EXPECT_THAT(refused(header + "4,1,2,-3\n"), HasSubstr("d.csv:2: count must be a whole number"));
  EXPECT_THAT(refused(header + "4,1,2,3\n5,1,2,3\n6,0,5,3\n0,0,90,3\n"),
              HasSubstr("the figures count different numbers of steps (3, 3, 3, 0, 3)"));
  EXPECT_THAT(refused(header + "0,0,180,1\n"), HasSubstr("d.csv:2: no bin (0, 180) in figure 0"));
  EXPECT_EQ(refused(header + "4,1,2,3\n5,1,2,3\n6,0,5,3\n6,1,5,3\n0,0,90,3\n"), "accepted");
}

}  // namespace
}  // namespace mthrl::metrics
