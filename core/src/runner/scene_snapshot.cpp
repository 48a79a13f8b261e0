#include "mthrl/runner/scene_snapshot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace mthrl::runner {

void SceneSnapshot::capture(const DrivingScene& scene) {
  const int lanes = scene.lane_count();
  if (lanes < 0 || lanes > kMaxLanes) {
    throw std::invalid_argument(
        fmt::format("SceneSnapshot: {} lanes, at most {} are supported", lanes, kMaxLanes));
  }
  ego_ = scene.ego();
  time_ = scene.time();
  lane_count_ = lanes;
  for (int lane = 0; lane < lanes; ++lane) {
    const Frenet f = scene.to_frenet(lane, ego_.x, ego_.y);
    lanes_[static_cast<std::size_t>(lane)] = {f.s, f.r, scene.lane_heading(lane, f.s),
                                              scene.lane_width(lane), scene.speed_limit(lane)};
  }
}

void SceneSnapshot::store(std::span<double, kValues> out) const {
  const VehicleState& e = ego_;
  const double head[] = {static_cast<double>(e.id),
                         e.x,
                         e.y,
                         e.heading,
                         e.speed,
                         e.length,
                         e.width,
                         static_cast<double>(e.lane),
                         e.crashed ? 1.0 : 0.0,
                         e.acceleration,
                         e.lateral_acceleration,
                         time_,
                         static_cast<double>(lane_count_)};
  static_assert(std::size(head) == 13);
  std::copy(std::begin(head), std::end(head), out.begin());
  for (int lane = 0; lane < kMaxLanes; ++lane) {
    const LaneAtEgo& l = lanes_[static_cast<std::size_t>(lane)];
    const double values[] = {l.s, l.r, l.heading, l.width, l.speed_limit};
    std::copy(std::begin(values), std::end(values), out.begin() + 13 + 5 * lane);
  }
}

void SceneSnapshot::restore(std::span<const double, kValues> v) {
  const auto integral = [](double x, double low, double high) {
    return x >= low && x <= high && std::floor(x) == x;
  };
  if (!integral(v[0], -1e9, 1e9) || !integral(v[7], -1, kMaxLanes) || (v[8] != 0 && v[8] != 1) ||
      !integral(v[12], 0, kMaxLanes)) {
    throw std::invalid_argument("SceneSnapshot: not the values of a snapshot");
  }
  ego_ = {.id = static_cast<int>(v[0]),
          .x = v[1],
          .y = v[2],
          .heading = v[3],
          .speed = v[4],
          .length = v[5],
          .width = v[6],
          .lane = static_cast<int>(v[7]),
          .crashed = v[8] != 0,
          .acceleration = v[9],
          .lateral_acceleration = v[10]};
  time_ = v[11];
  lane_count_ = static_cast<int>(v[12]);
  for (std::size_t lane = 0; lane < kMaxLanes; ++lane) {
    const double* l = v.data() + 13 + 5 * lane;
    lanes_[lane] = {l[0], l[1], l[2], l[3], l[4]};
  }
}

std::size_t SceneSnapshot::index(int lane) const {
  if (lane < 0 || lane >= lane_count_) {
    throw std::out_of_range(fmt::format("SceneSnapshot: no lane {}", lane));
  }
  return static_cast<std::size_t>(lane);
}

// The lane's centreline through the ego's foot point F = ego - r n, with tangent t = (cos h,
// sin h) and normal n = (-sin h, cos h) (positive r towards +y, scene.hpp).
Frenet SceneSnapshot::to_frenet(int lane, double x, double y) const {
  const LaneAtEgo& l = lanes_[index(lane)];
  const double c = std::cos(l.heading), s = std::sin(l.heading);
  const double dx = x - ego_.x, dy = y - ego_.y;
  return {l.s + dx * c + dy * s, l.r - dx * s + dy * c};
}

void SceneSnapshot::from_frenet(int lane, Frenet f, double* x, double* y) const {
  const LaneAtEgo& l = lanes_[index(lane)];
  const double c = std::cos(l.heading), s = std::sin(l.heading);
  const double ds = f.s - l.s, dr = f.r - l.r;
  *x = ego_.x + ds * c - dr * s;
  *y = ego_.y + ds * s + dr * c;
}

double SceneSnapshot::ego_centre_offset() const {
  return ego_.lane >= 0 && ego_.lane < lane_count_ ? lanes_[index(ego_.lane)].r : 0.0;
}

VehicleState SceneSnapshot::predict(int vehicle, double dt) const {
  if (vehicle != 0) throw std::out_of_range("SceneSnapshot: only the ego (index 0) is kept");
  VehicleState v = ego_;
  v.x += v.vx() * dt;
  v.y += v.vy() * dt;
  return v;
}

}  // namespace mthrl::runner
