#include "replay_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace highd {
namespace {

// A vehicle belongs to a lane within this distance of its edges (highway-env's neighbour rule).
constexpr double kLaneMargin = 1.0;

// Half-extent of rectangle r projected on the unit axis (ux, uy).
double half_extent(const mthrl::VehicleState& r, double ux, double uy) {
  const double c = std::cos(r.heading), s = std::sin(r.heading);
  return std::abs(c * ux + s * uy) * r.length / 2 + std::abs(-s * ux + c * uy) * r.width / 2;
}

}  // namespace

bool rectangles_overlap(const mthrl::VehicleState& a, const mthrl::VehicleState& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  for (const mthrl::VehicleState* r : {&a, &b}) {
    const double c = std::cos(r->heading), s = std::sin(r->heading);
    const double axes[2][2] = {{c, s}, {-s, c}};
    for (const auto& u : axes) {
      const double distance = std::abs(dx * u[0] + dy * u[1]);
      if (distance >= half_extent(a, u[0], u[1]) + half_extent(b, u[0], u[1])) return false;
    }
  }
  return true;
}

void ReplayScene::reset(const mthrl::highd::DirectionFrame* frame, double speed_limit) {
  frame_ = frame;
  speed_limit_ = speed_limit;
}

void ReplayScene::update(const mthrl::VehicleState& ego,
                         const std::vector<mthrl::VehicleState>& others, double time) {
  time_ = time;
  vehicles_.resize(1);
  vehicles_.insert(vehicles_.end(), others.begin(), others.end());
  for (mthrl::VehicleState& v : vehicles_) v.lane = frame_->lane_at(v.y);
  mthrl::VehicleState& me = vehicles_.front();
  const bool was_crashed = me.crashed && time > 0;
  me = ego;
  me.lane = frame_->lane_at(me.y);
  me.crashed = was_crashed;
  for (std::size_t i = 1; i < vehicles_.size() && !me.crashed; ++i) {
    me.crashed = rectangles_overlap(me, vehicles_[i]);
  }
}

void ReplayScene::check(int lane) const {
  if (lane < 0 || lane >= lane_count()) {
    throw std::out_of_range("highd scene: lane " + std::to_string(lane) + " does not exist (" +
                            std::to_string(lane_count()) + " lanes)");
  }
}

double ReplayScene::lane_width(int lane) const {
  check(lane);
  return frame_->lane_width(lane);
}

double ReplayScene::speed_limit(int lane) const {
  check(lane);
  return speed_limit_;
}

mthrl::Frenet ReplayScene::to_frenet(int lane, double x, double y) const {
  check(lane);
  return {x, y - frame_->lane_centre(lane)};
}

void ReplayScene::from_frenet(int lane, mthrl::Frenet f, double* x, double* y) const {
  check(lane);
  *x = f.s;
  *y = frame_->lane_centre(lane) + f.r;
}

double ReplayScene::lane_heading(int lane, double) const {
  check(lane);
  return 0;
}

int ReplayScene::neighbour_index(int lane, mthrl::Side side) const {
  if (lane < 0 || lane >= lane_count()) return -1;
  const double centre = frame_->lane_centre(lane);
  const double reach = frame_->lane_width(lane) / 2 + kLaneMargin;
  const double s = ego().x;
  int best = -1;
  for (std::size_t i = 1; i < vehicles_.size(); ++i) {
    const mthrl::VehicleState& v = vehicles_[i];
    if (std::abs(v.y - centre) > reach) continue;
    const bool ahead = v.x >= s;
    if (ahead != (side == mthrl::Side::kFront)) continue;
    if (best < 0 || (ahead ? v.x < vehicles_[static_cast<std::size_t>(best)].x
                           : v.x > vehicles_[static_cast<std::size_t>(best)].x)) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::optional<mthrl::VehicleState> ReplayScene::neighbour(int lane, mthrl::Side side) const {
  const int i = neighbour_index(lane, side);
  if (i < 0) return std::nullopt;
  return vehicles_[static_cast<std::size_t>(i)];
}

double ReplayScene::ego_centre_offset() const { return ego().y - frame_->lane_centre(ego().lane); }

double ReplayScene::ttc_to_leader(int lane, double cap) const {
  const int i = neighbour_index(lane, mthrl::Side::kFront);
  if (i < 0) return cap;
  const mthrl::VehicleState& me = ego();
  const mthrl::VehicleState& leader = vehicles_[static_cast<std::size_t>(i)];
  const double gap = leader.x - me.x - (me.length + leader.length) / 2;
  const double closing = me.speed * std::cos(me.heading) - leader.speed * std::cos(leader.heading);
  if (!(closing > 0)) return cap;
  if (gap <= 0) return 0;
  return std::min(gap / closing, cap);
}

mthrl::Violation ReplayScene::violation() const {
  const double y = ego().y;
  return {ego().crashed, y < frame_->left_edge() || y > frame_->right_edge()};
}

mthrl::VehicleState ReplayScene::predict(int index, double dt) const {
  if (index < 0 || index >= static_cast<int>(vehicles_.size())) {
    throw std::out_of_range("highd scene: no vehicle " + std::to_string(index));
  }
  mthrl::VehicleState s = vehicles_[static_cast<std::size_t>(index)];
  s.x += s.vx() * dt;
  s.y += s.vy() * dt;
  s.lane = frame_->lane_at(s.y);
  return s;
}

}  // namespace highd
