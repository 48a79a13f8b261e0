#include "collisions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace highway {
namespace {

// (diagonal_a + diagonal_b) / 2 for two 5 m x 2 m vehicles.
const double kDiagonal = std::sqrt(kLength * kLength + kWidth * kWidth);

// The rectangle's corners in highway-env's order, corner 0 repeated, and its centre.
struct Rectangle {
  double x[5], y[5];
  double centre_x, centre_y;
};

Rectangle rectangle(const Vehicle& v) {
  static constexpr double kCorners[4][2] = {{-kLength / 2, -kWidth / 2},
                                            {-kLength / 2, +kWidth / 2},
                                            {+kLength / 2, +kWidth / 2},
                                            {+kLength / 2, -kWidth / 2}};
  Rectangle r;
  const double c = v.cos_heading, s = v.sin_heading;
  for (int k = 0; k < 4; ++k) {
    r.x[k] = c * kCorners[k][0] + -s * kCorners[k][1] + v.x;
    r.y[k] = s * kCorners[k][0] + c * kCorners[k][1] + v.y;
  }
  r.x[4] = r.x[0];
  r.y[4] = r.y[0];
  r.centre_x = (((r.x[0] + r.x[1]) + r.x[2]) + r.x[3]) / 4;
  r.centre_y = (((r.y[0] + r.y[1]) + r.y[2]) + r.y[3]) / 4;
  return r;
}

void project(const Rectangle& r, double nx, double ny, double* lo, double* hi) {
  *lo = *hi = r.x[0] * nx + r.y[0] * ny;
  for (int k = 1; k < 5; ++k) {
    const double p = r.x[k] * nx + r.y[k] * ny;
    if (p < *lo) *lo = p;
    if (p > *hi) *hi = p;
  }
}

double interval_distance(double min_a, double max_a, double min_b, double max_b) {
  return min_a < min_b ? min_b - max_a : min_a - max_b;
}

// Insertion sort of vehicle indices by x (ties by index), cheap on nearly sorted input.
void sort_by_x(std::vector<int>& order, std::span<const Vehicle> vehicles) {
  auto less = [&](int a, int b) {
    const double xa = vehicles[static_cast<std::size_t>(a)].x;
    const double xb = vehicles[static_cast<std::size_t>(b)].x;
    return xa < xb || (xa == xb && a < b);
  };
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int key = order[i];
    std::size_t j = i;
    while (j > 0 && less(key, order[j - 1])) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = key;
  }
}

}  // namespace

SatResult separating_axis_test(const Vehicle& a, const Vehicle& b, double dt) {
  const Rectangle ra = rectangle(a), rb = rectangle(b);
  const double motion_x = a.vx() * dt - b.vx() * dt;
  const double motion_y = a.vy() * dt - b.vy() * dt;
  bool intersecting = true, will_intersect = true;
  double min_distance = std::numeric_limits<double>::infinity();
  double axis_x = 0, axis_y = 0;
  for (const Rectangle* polygon : {&ra, &rb}) {
    for (int k = 0; k < 4; ++k) {
      double nx = -polygon->y[k + 1] + polygon->y[k];
      double ny = polygon->x[k + 1] - polygon->x[k];
      const double norm = std::sqrt(nx * nx + ny * ny);
      nx /= norm;
      ny /= norm;
      double min_a, max_a, min_b, max_b;
      project(ra, nx, ny, &min_a, &max_a);
      project(rb, nx, ny, &min_b, &max_b);
      if (interval_distance(min_a, max_a, min_b, max_b) > 0) intersecting = false;
      const double velocity_projection = nx * motion_x + ny * motion_y;
      if (velocity_projection < 0) {
        min_a += velocity_projection;
      } else {
        max_a += velocity_projection;
      }
      const double distance = interval_distance(min_a, max_a, min_b, max_b);
      if (distance > 0) will_intersect = false;
      if (!intersecting && !will_intersect) break;
      if (std::abs(distance) < min_distance) {
        min_distance = std::abs(distance);
        const double dx = ra.centre_x - rb.centre_x, dy = ra.centre_y - rb.centre_y;
        const bool along = dx * nx + dy * ny > 0;
        axis_x = along ? nx : -nx;
        axis_y = along ? ny : -ny;
      }
    }
  }
  SatResult result{intersecting, will_intersect, 0, 0};
  if (will_intersect) {
    result.translation_x = min_distance * axis_x;
    result.translation_y = min_distance * axis_y;
  }
  return result;
}

void CollisionDetector::handle_pair(Vehicle& a, Vehicle& b, double dt) const {
  if (!(a.check_collisions || b.check_collisions)) return;
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::sqrt(dx * dx + dy * dy) > (kDiagonal + kDiagonal) / 2 + a.speed * dt) return;
  const SatResult sat = separating_axis_test(a, b, dt);
  if (sat.will_intersect) {
    a.impact_pending = b.impact_pending = true;
    a.impact_x = sat.translation_x / 2;
    a.impact_y = sat.translation_y / 2;
    b.impact_x = -sat.translation_x / 2;
    b.impact_y = -sat.translation_y / 2;
  }
  if (sat.intersecting) a.crashed = b.crashed = true;
}

void CollisionDetector::handle(std::span<Vehicle> vehicles, double dt, bool brute_force) {
  const std::size_t n = vehicles.size();
  if (brute_force) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) handle_pair(vehicles[i], vehicles[j], dt);
    }
    return;
  }
  if (order_.size() != n) {
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<int>(i);
  }
  sort_by_x(order_, vehicles);
  // No pair farther apart in x than the largest pre-check radius can pass it (with a margin
  // against rounding of the Euclidean distance).
  double fastest = 0;
  for (const Vehicle& v : vehicles) fastest = std::max(fastest, std::abs(v.speed));
  const double reach = (kDiagonal + fastest * dt) * (1 + 1e-9) + 1e-9;
  candidates_.clear();
  for (std::size_t p = 0; p < n; ++p) {
    const int i = order_[p];
    const double xi = vehicles[static_cast<std::size_t>(i)].x;
    for (std::size_t q = p + 1; q < n; ++q) {
      const int j = order_[q];
      if (vehicles[static_cast<std::size_t>(j)].x - xi > reach) break;
      candidates_.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  std::sort(candidates_.begin(), candidates_.end());
  for (const auto& [i, j] : candidates_) {
    handle_pair(vehicles[static_cast<std::size_t>(i)], vehicles[static_cast<std::size_t>(j)], dt);
  }
}

}  // namespace highway
