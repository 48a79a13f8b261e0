// The shared driving models of libmthrl_core (mthrl/driving/) on cases with known answers.

#include <gtest/gtest.h>

#include <cmath>

#include "mthrl/driving/idm.hpp"
#include "mthrl/driving/lane_follower.hpp"
#include "mthrl/driving/math.hpp"

namespace {

using namespace mthrl::driving;

TEST(HighwayDrivingModels, WrapToPiUsesPythonModulo) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrap_to_pi(kPi), -kPi);  // [-pi, pi)
  EXPECT_NEAR(wrap_to_pi(3 * kPi + 0.25), -kPi + 0.25, 1e-12);
  EXPECT_NEAR(wrap_to_pi(-3 * kPi - 0.25), kPi - 0.25, 1e-12);
  EXPECT_EQ(not_zero(0.0), 0.01);
  EXPECT_EQ(not_zero(-0.001), -0.01);
  EXPECT_EQ(not_zero(-2.0), -2.0);
}

TEST(HighwayDrivingModels, IdmEquilibriumGap) {
  // Following at the leader's speed, the IDM acceleration vanishes at
  // d = d* / sqrt(1 - (v / v0)^delta) (the reference README's 44.65 m for 20 m/s, v0 = 30).
  const IdmParams p;
  const double v = 20, v0 = 30;
  const double d = idm_desired_gap(p, v, 0) / std::sqrt(1 - std::pow(v / v0, p.delta));
  const IdmLeader leader{d, 0};
  EXPECT_NEAR(d, 44.65, 0.01);
  EXPECT_NEAR(idm_acceleration(p, v, v0, &leader), 0, 1e-12);
  EXPECT_DOUBLE_EQ(idm_acceleration(p, 0, v0, nullptr), p.comfort_acc_max);
  EXPECT_DOUBLE_EQ(idm_target_speed(45, 30), 30);
  EXPECT_DOUBLE_EQ(idm_target_speed(-1, 30), 0);
}

TEST(HighwayDrivingModels, LaneFollowerAndSpeedControl) {
  const LaneFollowerParams p;
  // On the centreline with the lane's heading: no steering.
  EXPECT_EQ(lane_steering(p, {0, 0, 0, 20}), 0);
  // Left of the line (r > 0): steer right (negative), bounded by max_steering.
  const double s = lane_steering(p, {1.0, 0, 0, 20});
  EXPECT_LT(s, 0);
  EXPECT_GE(s, -p.max_steering);
  EXPECT_DOUBLE_EQ(lane_steering(p, {0, 0, 3.0, 0.5}), -p.max_steering);
  EXPECT_DOUBLE_EQ(speed_control(p, 25, 20), 5 / 0.6);
}

}  // namespace
