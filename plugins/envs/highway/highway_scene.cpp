#include "highway_scene.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "highway_env_reward.hpp"
#include "mthrl/driving/bicycle.hpp"

namespace highway {

void HighwayScene::refresh(double time) {
  time_ = time;
  const auto vehicles = sim_.vehicles();
  states_.resize(vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const Vehicle& v = vehicles[i];
    mthrl::VehicleState& s = states_[i];
    s.id = static_cast<int>(i);
    s.x = v.x;
    s.y = v.y;
    s.heading = v.heading;
    s.speed = v.speed;
    s.length = kLength;
    s.width = kWidth;
    s.lane = v.lane;
    s.crashed = v.crashed;
    // The command the last step integrated; across the heading, v times its yaw rate.
    s.acceleration = v.applied.acceleration;
    s.lateral_acceleration = v.speed * mthrl::driving::bicycle_yaw_rate(
                                           sim_.params().bicycle, v.speed, v.applied.steering);
  }
}

const StraightLane& HighwayScene::checked(int lane) const {
  if (lane < 0 || lane >= lane_count()) {
    throw std::out_of_range("highway scene: lane " + std::to_string(lane) + " does not exist (" +
                            std::to_string(lane_count()) + " lanes)");
  }
  return sim_.road().lane(lane);
}

mthrl::Frenet HighwayScene::to_frenet(int lane, double x, double y) const {
  const LanePoint p = checked(lane).local(x, y);
  return {p.s, p.r};
}

void HighwayScene::from_frenet(int lane, mthrl::Frenet f, double* x, double* y) const {
  checked(lane).position(f.s, f.r, x, y);
}

double HighwayScene::lane_heading(int lane, double) const { return checked(lane).heading(); }

std::optional<mthrl::VehicleState> HighwayScene::neighbour(int lane, mthrl::Side side) const {
  if (lane < 0 || lane >= lane_count()) return std::nullopt;
  const Neighbours n = sim_.occupancy().around(lane, 0);
  const int index = side == mthrl::Side::kFront ? n.front : n.rear;
  if (index < 0) return std::nullopt;
  return states_[static_cast<std::size_t>(index)];
}

double HighwayScene::ego_centre_offset() const {
  return sim_.occupancy().local(sim_.vehicle(0).lane, 0).r;
}

double HighwayScene::ttc_to_leader(int lane, double cap) const {
  if (lane < 0 || lane >= lane_count()) return cap;
  const int front = sim_.occupancy().around(lane, 0).front;
  if (front < 0) return cap;
  const StraightLane& l = sim_.road().lane(lane);
  const Vehicle& ego = sim_.vehicle(0);
  const Vehicle& leader = sim_.vehicle(front);
  const double gap = sim_.occupancy().local(lane, front).s - sim_.occupancy().local(lane, 0).s -
                     kLength;  // bumper to bumper: half a length each
  const double closing = ego.speed * std::cos(ego.heading - l.heading()) -
                         leader.speed * std::cos(leader.heading - l.heading());
  if (!(closing > 0)) return cap;
  if (gap <= 0) return 0;
  return std::min(gap / closing, cap);
}

mthrl::Violation HighwayScene::violation() const {
  return {sim_.vehicle(0).crashed, !on_road(sim_, 0)};
}

mthrl::VehicleState HighwayScene::predict(int index, double dt) const {
  if (index < 0 || index >= static_cast<int>(states_.size())) {
    throw std::out_of_range("highway scene: no vehicle " + std::to_string(index));
  }
  mthrl::VehicleState s = states_[static_cast<std::size_t>(index)];
  const Vehicle& v = sim_.vehicle(index);
  s.x += v.vx() * dt;
  s.y += v.vy() * dt;
  s.lane = sim_.road().closest_lane(s.x, s.y, s.heading);
  return s;
}

}  // namespace highway
