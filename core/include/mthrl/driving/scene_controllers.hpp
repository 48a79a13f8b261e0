#pragma once
// highway-env's rule-based controllers fed from a DrivingScene: the lane-following steering and
// the IDM acceleration of the ego (mthrl/driving/ holds the models themselves). With Stanley
// (stanley.hpp) they form the conservative prior of the low-level safety correction (IDM +
// Stanley) and the rule-based low level of Gen-H-RL (PID: lane follower + speed control).

#include "mthrl/driving/idm.hpp"
#include "mthrl/driving/lane_follower.hpp"
#include "mthrl/export.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::driving {

// The steering that brings the ego onto the centreline of `target_lane` [rad].
MTHRL_API double lane_following_steering(const DrivingScene& scene, int target_lane,
                                         const driving::LaneFollowerParams& params = {});

// The ego's IDM acceleration behind the leader in its current lane (free road when there is
// none), with `target_speed` clipped to the lane's speed limit and the result to +-acc_max.
MTHRL_API double idm_ego_acceleration(const DrivingScene& scene, double target_speed,
                                      const driving::IdmParams& params = {});

}  // namespace mthrl::driving
