#include "idm_mobil.hpp"

#include <algorithm>
#include <cmath>

#include "mthrl/driving/math.hpp"

namespace highway {
namespace {

using mthrl::driving::clip;

const Vehicle& at(const TrafficContext& c, int i) {
  return c.vehicles[static_cast<std::size_t>(i)];
}
Vehicle& at_mut(TrafficContext& c, int i) { return c.vehicles[static_cast<std::size_t>(i)]; }

// Distance from `from` to `to` along the lane of `from` (highway-env's lane_distance_to).
double lane_distance(const TrafficContext& c, int from, int to) {
  const int lane = at(c, from).lane;
  return c.occupancy.local(lane, to).s - c.occupancy.local(lane, from).s;
}

// Follower minus leader velocity, projected on the follower's heading.
double closing_speed(const TrafficContext& c, int follower, int leader) {
  const Vehicle& f = at(c, follower);
  const Vehicle& l = at(c, leader);
  return mthrl::driving::projected_closing_speed(f.vx(), f.vy(), l.vx(), l.vy(), f.cos_heading,
                                                 f.sin_heading);
}

double desired_gap(const TrafficContext& c, int follower, int leader) {
  return mthrl::driving::idm_desired_gap(c.params.idm, at(c, follower).speed,
                                         closing_speed(c, follower, leader));
}

void set_target_lane(TrafficContext& c, int index, int lane) {
  Vehicle& v = at_mut(c, index);
  v.target_lane = lane;
  auto it = std::find(c.changing_lane.begin(), c.changing_lane.end(), index);
  const bool changing = v.lane != v.target_lane;
  if (changing && it == c.changing_lane.end()) c.changing_lane.push_back(index);
  if (!changing && it != c.changing_lane.end()) c.changing_lane.erase(it);
}

// MOBIL with highway-env's rules: no self-braking test; the new follower must not brake harder
// than the imposed limit; accept when the (politeness-weighted) gain reaches the threshold.
bool mobil(const TrafficContext& c, int self, int lane) {
  const TrafficParams& p = c.params;
  const Neighbours next = c.occupancy.around(lane, self);
  const double new_following_a = idm_acceleration_for(c, self, next.rear, next.front);
  const double new_following_pred_a = idm_acceleration_for(c, self, next.rear, self);
  if (new_following_pred_a < -p.lane_change_max_braking_imposed) return false;
  const Neighbours old = c.occupancy.around(at(c, self).lane, self);
  const double self_pred_a = idm_acceleration_for(c, self, self, next.front);
  const double self_a = idm_acceleration_for(c, self, self, old.front);
  const double old_following_a = idm_acceleration_for(c, self, old.rear, self);
  const double old_following_pred_a = idm_acceleration_for(c, self, old.rear, old.front);
  const double jerk = self_pred_a - self_a +
                      p.politeness * (new_following_pred_a - new_following_a +
                                      old_following_pred_a - old_following_a);
  return !(jerk < p.lane_change_min_acc_gain);
}

// An ongoing change is aborted when another IDM vehicle, not yet in the target lane, aims at it
// within the desired gap ahead. Which one triggers does not matter, so only current lane
// changers are scanned.
void maybe_abort_lane_change(TrafficContext& c, int self) {
  const Vehicle& v = at(c, self);
  for (int other : c.changing_lane) {
    const Vehicle& o = at(c, other);
    if (other == self || o.lane == v.target_lane || o.target_lane != v.target_lane) continue;
    const double d = lane_distance(c, self, other);
    if (0 < d && d < desired_gap(c, self, other)) {
      set_target_lane(c, self, v.lane);
      return;
    }
  }
}

void change_lane_policy(TrafficContext& c, int self) {
  Vehicle& v = at_mut(c, self);
  if (v.lane != v.target_lane) {
    maybe_abort_lane_change(c, self);
    return;
  }
  if (!(c.params.lane_change_delay < v.timer)) return;
  v.timer = 0;
  int target = v.target_lane;
  for (int lane : {v.lane - 1, v.lane + 1}) {
    if (lane < 0 || lane >= c.road.lane_count()) continue;
    if (!c.road.lane(lane).reachable_from(c.occupancy.local(lane, self))) continue;
    if (std::abs(v.speed) < 1) continue;
    if (mobil(c, self, lane)) target = lane;
  }
  if (target != v.target_lane) set_target_lane(c, self, target);
}

double steering_control(const TrafficContext& c, int self) {
  const Vehicle& v = at(c, self);
  const StraightLane& lane = c.road.lane(v.target_lane);
  mthrl::driving::LaneTrackingInput input;
  input.lateral_offset = c.occupancy.local(v.target_lane, self).r;
  input.future_lane_heading = lane.heading();  // straight lane: the same at every s
  input.heading = v.heading;
  input.speed = v.speed;
  return mthrl::driving::lane_steering(c.params.follower, input);
}

}  // namespace

double idm_acceleration_for(const TrafficContext& c, int self, int follower, int leader) {
  if (follower < 0) return 0;
  const Vehicle& f = at(c, follower);
  const double target_speed = mthrl::driving::idm_target_speed(
      f.has_target_speed ? f.target_speed : 0.0, c.road.lane(f.lane).speed_limit());
  mthrl::driving::IdmParams params = c.params.idm;
  params.delta = at(c, self).delta;
  if (leader < 0) return mthrl::driving::idm_acceleration(params, f.speed, target_speed, nullptr);
  const mthrl::driving::IdmLeader ahead{lane_distance(c, follower, leader),
                                        closing_speed(c, follower, leader)};
  return mthrl::driving::idm_acceleration(params, f.speed, target_speed, &ahead);
}

void act_idm(TrafficContext& c, int self) {
  if (at(c, self).crashed) return;
  // follow_road() is a no-op: a single straight segment has no next lane.
  if (at(c, self).enable_lane_change) change_lane_policy(c, self);
  const double max_steering = c.params.follower.max_steering;
  const double steering = clip(steering_control(c, self), -max_steering, max_steering);

  const Vehicle& v = at(c, self);
  double acceleration = idm_acceleration_for(c, self, self, c.occupancy.around(v.lane, self).front);
  if (v.lane != v.target_lane) {
    const int front = c.occupancy.around(v.target_lane, self).front;
    acceleration = std::min(acceleration, idm_acceleration_for(c, self, self, front));
  }
  const double acc_max = c.params.idm.acc_max;
  Vehicle& out = at_mut(c, self);
  out.command.steering = steering;
  out.command.acceleration = clip(acceleration, -acc_max, acc_max);
}

}  // namespace highway
