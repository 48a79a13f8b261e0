#include "road.hpp"

#include <cmath>

#include "mthrl/driving/math.hpp"

namespace highway {

// highway-env tests on-lane extents against Vehicle.LENGTH.
constexpr double kVehicleLength = 5.0;

StraightLane::StraightLane(double x0, double y0, double x1, double y1, double width,
                           double speed_limit)
    : x0_(x0), y0_(y0), width_(width), speed_limit_(speed_limit) {
  const double dx = x1 - x0, dy = y1 - y0;
  heading_ = std::atan2(dy, dx);
  length_ = std::sqrt(dx * dx + dy * dy);
  dir_x_ = dx / length_;
  dir_y_ = dy / length_;
}

LanePoint StraightLane::local(double x, double y) const {
  const double dx = x - x0_, dy = y - y0_;
  return {dx * dir_x_ + dy * dir_y_, dx * -dir_y_ + dy * dir_x_};
}

void StraightLane::position(double s, double r, double* x, double* y) const {
  *x = x0_ + s * dir_x_ + r * -dir_y_;
  *y = y0_ + s * dir_y_ + r * dir_x_;
}

bool StraightLane::on_lane(LanePoint p, double margin) const {
  return std::abs(p.r) <= width_ / 2 + margin && -kVehicleLength <= p.s &&
         p.s < length_ + kVehicleLength;
}

bool StraightLane::reachable_from(LanePoint p) const {
  return std::abs(p.r) <= 2 * width_ && 0 <= p.s && p.s < length_ + kVehicleLength;
}

double StraightLane::distance_with_heading(LanePoint p, double heading) const {
  const double angle = std::abs(mthrl::driving::wrap_to_pi(heading - heading_));
  return std::abs(p.r) + std::max(p.s - length_, 0.0) + std::max(0 - p.s, 0.0) + 1.0 * angle;
}

Road::Road(int lanes, double lane_width, double length, double speed_limit) {
  lanes_.reserve(static_cast<std::size_t>(lanes));
  for (int i = 0; i < lanes; ++i) {
    lanes_.emplace_back(0.0, i * lane_width, length, i * lane_width, lane_width, speed_limit);
  }
}

int Road::closest_lane(double x, double y, double heading) const {
  int best = 0;
  double best_distance = 0;
  for (int i = 0; i < lane_count(); ++i) {
    const StraightLane& l = lane(i);
    const double d = l.distance_with_heading(l.local(x, y), heading);
    if (i == 0 || d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  return best;
}

bool Road::on_road(int lane_id, double x, double y) const {
  const StraightLane& l = lane(lane_id);
  return l.on_lane(l.local(x, y), 0.0);
}

}  // namespace highway
