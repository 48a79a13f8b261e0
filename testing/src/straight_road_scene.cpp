#include "mthrl/testing/straight_road_scene.hpp"

#include <algorithm>
#include <cmath>

namespace mthrl::testing {

StraightRoadScene::StraightRoadScene(int lanes, double width, double speed_limit)
    : lanes_(lanes), width_(width), speed_limit_(speed_limit), vehicles_(1) {
  vehicles_[0].id = 0;
  vehicles_[0].lane = 0;
}

StraightRoadScene::~StraightRoadScene() = default;

void StraightRoadScene::refresh_lanes() {
  for (VehicleState& v : vehicles_) {
    v.lane = std::clamp(static_cast<int>(std::lround(v.y / width_)), 0, lanes_ - 1);
  }
}

Frenet StraightRoadScene::to_frenet(int lane, double x, double y) const {
  return {x, y - lane * width_};
}

void StraightRoadScene::from_frenet(int lane, Frenet f, double* x, double* y) const {
  *x = f.s;
  *y = f.r + lane * width_;
}

std::optional<VehicleState> StraightRoadScene::neighbour(int lane, Side side) const {
  if (lane < 0 || lane >= lanes_) return std::nullopt;
  const double s = ego().x;
  std::optional<VehicleState> best;
  for (std::size_t i = 1; i < vehicles_.size(); ++i) {
    const VehicleState& v = vehicles_[i];
    if (std::abs(to_frenet(lane, v.x, v.y).r) > width_ / 2) continue;
    const bool ahead = v.x >= s;
    if (ahead != (side == Side::kFront)) continue;
    if (!best || std::abs(v.x - s) < std::abs(best->x - s)) best = v;
  }
  return best;
}

double StraightRoadScene::ego_centre_offset() const {
  return to_frenet(ego().lane, ego().x, ego().y).r;
}

double StraightRoadScene::ttc_to_leader(int lane, double cap) const {
  const std::optional<VehicleState> front = neighbour(lane, Side::kFront);
  if (!front) return cap;
  const double gap = front->x - ego().x - (front->length + ego().length) / 2;
  const double closing = ego().vx() - front->vx();
  if (closing <= 0) return cap;
  return std::clamp(gap / closing, 0.0, cap);
}

Violation StraightRoadScene::violation() const {
  Violation v;
  v.collision = ego().crashed;
  v.off_road = std::abs(ego_centre_offset()) > width_ / 2 &&
               (ego().y < -width_ / 2 || ego().y > (lanes_ - 0.5) * width_);
  return v;
}

VehicleState StraightRoadScene::predict(int index, double dt) const {
  VehicleState v = vehicles_.at(index);
  v.x += v.vx() * dt;
  v.y += v.vy() * dt;
  return v;
}

}  // namespace mthrl::testing
