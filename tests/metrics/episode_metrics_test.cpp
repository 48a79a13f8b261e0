// EpisodeMetrics on hand-built episodes of a StraightRoadScene (3 lanes of 4 m, lane i centred at
// y = 4 i) whose metrics are known.

#include "mthrl/metrics/episode_metrics.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::metrics {
namespace {

constexpr double kWidth = 4.0;

class EpisodeMetricsTest : public ::testing::Test {
 protected:
  EpisodeMetricsTest() : scene_(3, kWidth) {
    scene_.ego_state() = {.id = 0, .x = 0, .y = kWidth, .speed = 20, .lane = 1};
  }

  // Moves the ego to lateral position y (refreshing its lane) and records one step.
  void step_at(double y, StepRecordInput in = {}) {
    scene_.ego_state().y = y;
    scene_.refresh_lanes();
    metrics_.record_step(scene_, in);
  }
  // Records an episode of the ego at these lateral positions, from lane 1.
  double lane_changes(std::initializer_list<double> ys) {
    scene_.ego_state().y = kWidth;
    scene_.refresh_lanes();
    metrics_.begin(scene_);
    for (double y : ys) step_at(y);
    return metrics_.finish().tlc;
  }

  testing::StraightRoadScene scene_;
  EpisodeMetrics metrics_;
};

TEST_F(EpisodeMetricsTest, TotalRewardIsThePeriodTimesTheSumOfTheScoringReward) {
  metrics_.begin(scene_);
  for (double r : {1.0, 2.0, 3.0}) {
    step_at(kWidth, {
                        .scoring_reward = r,
                        .training_reward = r - 1,
                        .period = 0.1,
                    });
  }
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.tr, 0.1 * (1 + 2 + 3));
  EXPECT_DOUBLE_EQ(s.tr_train, 0.1 * (0 + 1 + 2));
  EXPECT_EQ(s.steps, 3);
  EXPECT_DOUBLE_EQ(s.time_s, 0.3);
}

TEST_F(EpisodeMetricsTest, SafetyColumnsAreMeansAndCountsOfTheSafetyRecords) {
  metrics_.begin(scene_);
  step_at(kWidth, {.safety = {.risk_low = 0.5, .high_corrected = true, .low_corrected = true}});
  step_at(kWidth, {.safety = {.risk_low = 0.25, .high_corrected = true, .stop = true}});
  step_at(kWidth, {.safety = {.risk_low = 0.0}});
  step_at(kWidth, {.safety = {.risk_low = 0.25, .stop = true}});
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.k_low, 1.0 / 4);
  EXPECT_DOUBLE_EQ(s.high_corrected, 2.0 / 4);
  EXPECT_DOUBLE_EQ(s.low_corrected, 1.0 / 4);
  EXPECT_EQ(s.safety_stops, 2.0);
  // The next episode starts from nothing.
  metrics_.begin(scene_);
  step_at(kWidth, {.safety = {.risk_low = 0.125}});
  const EpisodeSummary next = metrics_.finish();
  EXPECT_DOUBLE_EQ(next.k_low, 0.125);
  EXPECT_EQ(next.high_corrected, 0.0);
  EXPECT_EQ(next.low_corrected, 0.0);
  EXPECT_EQ(next.safety_stops, 0.0);
}

TEST_F(EpisodeMetricsTest, TrainingRewardDefaultsToTheScoringReward) {
  metrics_.begin(scene_);
  step_at(kWidth, {
                      .scoring_reward = 0.8,
                      .period = 0.5,
                  });
  step_at(kWidth, {
                      .scoring_reward = -0.2,
                      .period = 0.5,
                  });
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.tr, 0.5 * 0.8 + 0.5 * -0.2);
  EXPECT_DOUBLE_EQ(s.tr_train, s.tr);
  EXPECT_DOUBLE_EQ(s.time_s, 1.0);
}

TEST_F(EpisodeMetricsTest, DrivingSpeedIsTheMeanSpeedAfterEachStep) {
  scene_.ego_state().speed = 99;  // the state at reset is not a sample
  metrics_.begin(scene_);
  for (double v : {10.0, 20.0, 36.0}) {
    scene_.ego_state().speed = v;
    step_at(kWidth);
  }
  EXPECT_DOUBLE_EQ(metrics_.finish().ds, 22.0);
}

TEST_F(EpisodeMetricsTest, SteeringAndAccelerationAreMeansOfTheirAbsoluteValues) {
  metrics_.begin(scene_);
  step_at(kWidth, {
                      .steering = -0.1,
                      .acceleration = -3,
                  });
  step_at(kWidth, {
                      .steering = 0.2,
                      .acceleration = 1,
                  });
  step_at(kWidth, {
                      .steering = 0.0,
                      .acceleration = 2,
                  });
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.as, 0.1);
  EXPECT_DOUBLE_EQ(s.aa, 2.0);
}

TEST_F(EpisodeMetricsTest, CentrelineDepartureIsTheMeanAbsoluteOffsetFromTheCurrentLane) {
  metrics_.begin(scene_);
  step_at(kWidth + 0.5);
  step_at(kWidth - 1.0);
  step_at(2 * kWidth - 1.5);  // in lane 2, 1.5 m right of its centre
  EXPECT_DOUBLE_EQ(metrics_.finish().cdd, (0.5 + 1.0 + 1.5) / 3);
}

TEST_F(EpisodeMetricsTest, LaneChangeCountsOnceThoughTheLaneIndexFlickers) {
  // Straddling the line between lanes 1 and 2 (y = 6) flips the lane index three times before
  // the ego settles in lane 2.
  EXPECT_EQ(lane_changes({4.0, 5.9, 6.1, 5.9, 6.2, 7.2, 8.0, 8.0}), 1);
}

TEST_F(EpisodeMetricsTest, ManoeuvreAbortedBackIntoTheLaneCountsNothing) {
  EXPECT_EQ(lane_changes({4.0, 5.5, 6.3, 5.5, 4.0}), 0);
}

TEST_F(EpisodeMetricsTest, ChangeThereAndBackCountsTwice) {
  EXPECT_EQ(lane_changes({4.0, 6.5, 8.0, 6.5, 4.0}), 2);
}

TEST_F(EpisodeMetricsTest, ChangeUnderWayWhenTheEpisodeEndsCounts) {
  EXPECT_EQ(lane_changes({4.0, 5.5, 6.3}), 1);
}

TEST_F(EpisodeMetricsTest, JumpAcrossTwoLanesCountsTwo) {
  scene_.ego_state().y = 0;
  scene_.refresh_lanes();
  metrics_.begin(scene_);
  step_at(2 * kWidth);
  EXPECT_EQ(metrics_.finish().tlc, 2);
}

TEST_F(EpisodeMetricsTest, SettleFractionSetsHowCloseToTheCentreAChangeCounts) {
  metrics_ = EpisodeMetrics({.settle_fraction = 0.1});  // within 0.4 m of the centre
  EXPECT_EQ(lane_changes({4.0, 7.5, 7.5}), 1);          // ends mid-manoeuvre: counted at finish
  EXPECT_EQ(lane_changes({4.0, 7.5, 4.0}), 0);          // never within 0.4 m of lane 2's centre
}

TEST_F(EpisodeMetricsTest, CollisionCountsAtItsOnset) {
  metrics_.begin(scene_);
  for (bool crashed : {false, false, true, true, false}) {
    scene_.ego_state().crashed = crashed;
    step_at(kWidth);
  }
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.cr_step, 1.0 / 5);
  EXPECT_DOUBLE_EQ(s.cr_episode, 1.0);
}

TEST_F(EpisodeMetricsTest, TwoCollisionsAndNone) {
  metrics_.begin(scene_);
  for (bool crashed : {true, false, true, false}) {
    scene_.ego_state().crashed = crashed;
    step_at(kWidth);
  }
  EXPECT_DOUBLE_EQ(metrics_.finish().cr_step, 2.0 / 4);

  scene_.ego_state().crashed = false;
  metrics_.begin(scene_);
  step_at(kWidth);
  EXPECT_DOUBLE_EQ(metrics_.finish().cr_step, 0.0);
  EXPECT_DOUBLE_EQ(metrics_.finish().cr_episode, 0.0);
}

TEST_F(EpisodeMetricsTest, TimeToCollisionWithAClosingLeaderInTheCurrentLane) {
  // Ego 20 m/s; leader 30 m ahead (25 m bumper to bumper, both 5 m long) at 15 m/s: TTC 5 s,
  // then 15 m ahead: TTC 2 s. Lane 2 has no leader: TTC-T is the cap.
  scene_.add_vehicle({.id = 1, .x = 30, .y = kWidth, .speed = 15, .lane = 1});
  metrics_.begin(scene_);
  step_at(kWidth, {.target_lane = 2});
  scene_.vehicle_state(1).x = 15;
  step_at(kWidth, {.target_lane = 2});
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.ttc_c, (5.0 + 2.0) / 2);
  EXPECT_DOUBLE_EQ(s.ttc_t, 10.0);
}

TEST_F(EpisodeMetricsTest, TimeToCollisionInTheTargetLaneIsCappedAtTenSeconds) {
  // Target-lane leader: 205 m ahead closing at 5 m/s (TTC 40 s, capped to 10), then 55 m ahead
  // (TTC 10 s exactly), then 30 m ahead (TTC 5 s). No leader in the current lane.
  scene_.add_vehicle({.id = 1, .x = 205, .y = 2 * kWidth, .speed = 15, .lane = 2});
  metrics_.begin(scene_);
  for (double x : {205.0, 55.0, 30.0}) {
    scene_.vehicle_state(1).x = x;
    step_at(kWidth, {.target_lane = 2});
  }
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.ttc_t, (10.0 + 10.0 + 5.0) / 3);
  EXPECT_DOUBLE_EQ(s.ttc_c, 10.0);
}

TEST_F(EpisodeMetricsTest, LeaderThatIsNotClosingGivesTheCapAndTheCapIsAnOption) {
  scene_.add_vehicle({.id = 1, .x = 30, .y = kWidth, .speed = 25, .lane = 1});
  metrics_.begin(scene_);
  step_at(kWidth);
  EXPECT_DOUBLE_EQ(metrics_.finish().ttc_c, 10.0);

  metrics_ = EpisodeMetrics({.ttc_cap = 4.0});
  scene_.vehicle_state(1).speed = 15;  // TTC 5 s, above the cap
  metrics_.begin(scene_);
  step_at(kWidth);
  EXPECT_DOUBLE_EQ(metrics_.finish().ttc_c, 4.0);
}

TEST_F(EpisodeMetricsTest, TargetLaneEqualToTheCurrentLaneGivesEqualTtcs) {
  // Leaders 30 m ahead in lane 1 (TTC 5 s) and 20 m ahead in lane 2 (TTC 3 s).
  scene_.add_vehicle({.id = 1, .x = 30, .y = kWidth, .speed = 15, .lane = 1});
  scene_.add_vehicle({.id = 2, .x = 20, .y = 2 * kWidth, .speed = 15, .lane = 2});
  metrics_ = EpisodeMetrics({.keep_samples = true});
  metrics_.begin(scene_);
  step_at(kWidth, {.target_lane = 1});
  step_at(kWidth);            // no guidance: the ego's lane, 1
  step_at(2 * kWidth - 1.0);  // no guidance, now in lane 2
  const EpisodeSummary s = metrics_.finish();
  EXPECT_DOUBLE_EQ(s.ttc_c, (5.0 + 5.0 + 3.0) / 3);
  EXPECT_DOUBLE_EQ(s.ttc_t, s.ttc_c);
  EXPECT_EQ(metrics_.samples()[1].target_lane, 1);
  EXPECT_EQ(metrics_.samples()[2].target_lane, 2);
}

TEST_F(EpisodeMetricsTest, BeginStartsAFreshEpisode) {
  metrics_.begin(scene_);
  step_at(kWidth + 1, {
                          .steering = 0.3,
                          .scoring_reward = 5,
                      });
  step_at(2 * kWidth);
  metrics_.begin(scene_);
  scene_.ego_state().speed = 12;
  step_at(kWidth, {
                      .scoring_reward = 1,
                      .period = 0.1,
                  });
  const EpisodeSummary s = metrics_.finish();
  EXPECT_EQ(s.steps, 1);
  EXPECT_DOUBLE_EQ(s.tr, 0.1);
  EXPECT_DOUBLE_EQ(s.as, 0.0);
  EXPECT_DOUBLE_EQ(s.cdd, 0.0);
  EXPECT_DOUBLE_EQ(s.ds, 12.0);
  EXPECT_EQ(s.tlc, 1);  // from lane 2, where the last episode ended, to lane 1
}

TEST_F(EpisodeMetricsTest, SamplesAreKeptOnRequestAndHandedToTheSink) {
  scene_.add_vehicle({.id = 1, .x = 30, .y = kWidth, .speed = 15, .lane = 1});
  metrics_ = EpisodeMetrics({.keep_samples = true});
  std::vector<StepSample> seen;
  metrics_.set_step_sink([&](const StepSample& s) { seen.push_back(s); });
  metrics_.begin(scene_);
  scene_.set_time(0.1);
  scene_.ego_state().crashed = true;
  step_at(kWidth - 0.5,
          {.steering = -0.05, .acceleration = -2, .scoring_reward = 0.7, .target_lane = 2});
  ASSERT_EQ(metrics_.samples().size(), 1u);
  ASSERT_EQ(seen.size(), 1u);
  const StepSample& s = metrics_.samples()[0];
  EXPECT_EQ(s.step, 0);
  EXPECT_DOUBLE_EQ(s.time_s, 0.1);
  EXPECT_DOUBLE_EQ(s.speed, 20);
  EXPECT_DOUBLE_EQ(s.acceleration, -2);
  EXPECT_DOUBLE_EQ(s.steering, -0.05);
  EXPECT_DOUBLE_EQ(s.centre_offset, -0.5);
  EXPECT_DOUBLE_EQ(s.ttc_current, 5);
  EXPECT_DOUBLE_EQ(s.ttc_target, 10);
  EXPECT_EQ(s.lane, 1);
  EXPECT_EQ(s.target_lane, 2);
  EXPECT_TRUE(s.collision);
  EXPECT_DOUBLE_EQ(s.scoring_reward, 0.7);
  EXPECT_DOUBLE_EQ(seen[0].ttc_current, s.ttc_current);

  metrics_.begin(scene_);
  EXPECT_TRUE(metrics_.samples().empty());
}

TEST_F(EpisodeMetricsTest, SamplesAreNotKeptByDefault) {
  metrics_.begin(scene_);
  step_at(kWidth);
  EXPECT_TRUE(metrics_.samples().empty());
  EXPECT_EQ(metrics_.steps(), 1);
}

TEST_F(EpisodeMetricsTest, MisuseAndBadInputAreErrors) {
  EXPECT_THROW(metrics_.record_step(scene_, {}), std::logic_error);
  metrics_.begin(scene_);
  EXPECT_THROW(metrics_.finish(), std::logic_error);
  EXPECT_THROW(metrics_.record_step(scene_, {.period = 0}), std::invalid_argument);
  EXPECT_THROW(metrics_.record_step(scene_, {.target_lane = 3}), std::invalid_argument);
  EXPECT_THROW(metrics_.record_step(scene_, {.target_lane = -2}), std::invalid_argument);
  EXPECT_THROW(EpisodeMetrics({.ttc_cap = 0}), std::invalid_argument);
  EXPECT_THROW(EpisodeMetrics({.settle_fraction = 0.6}), std::invalid_argument);
  try {
    metrics_.record_step(scene_, {.target_lane = 3});
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "metrics: target lane 3 outside 0..2");
  }
  EXPECT_EQ(metrics_.steps(), 0);  // rejected steps count nothing
}

}  // namespace
}  // namespace mthrl::metrics
