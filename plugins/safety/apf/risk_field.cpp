#include "risk_field.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mthrl::apf {

namespace {

struct LaneFrameMotion {
  double s, r, vs, vr, as, ar;
};

// A vehicle's position, velocity and acceleration on the Frenet frame of `lane`.
LaneFrameMotion on_lane(const DrivingScene& scene, int lane, const VehicleState& v) {
  const Frenet f = scene.to_frenet(lane, v.x, v.y);
  const double angle = v.heading - scene.lane_heading(lane, f.s);
  const double c = std::cos(angle), s = std::sin(angle);
  return {f.s,
          f.r,
          v.speed * c,
          v.speed * s,
          v.acceleration * c - v.lateral_acceleration * s,
          v.acceleration * s + v.lateral_acceleration * c};
}

// The prototype's minimum safe distances (docs/algorithms.md), as 1 / X_s^2 and 1 / Y_s^2.
void safe_distances(const VehicleState& ego, const VehicleState& other, double dvs, double dvr,
                    const RiskOptions& o, FieldSource& out) {
  const double x_s = (ego.length + other.length) / 2 + std::abs(ego.speed) * o.safe_time +
                     dvs * dvs / (2 * o.max_deceleration);
  const double y_s = (ego.width + other.width) / 2 + dvr * dvr / (2 * o.max_deceleration);
  out.inv_x2 = 1 / (x_s * x_s);
  out.inv_y2 = 1 / (y_s * y_s);
}

}  // namespace

void gather_neighbours(const DrivingScene& scene, int reference_lane, const RiskOptions& options,
                       Neighbours& out) {
  out.lane = reference_lane;
  out.time = scene.time();
  out.count = 0;
  const VehicleState& ego = scene.ego();
  const LaneFrameMotion e = on_lane(scene, reference_lane, ego);
  for (int lane = ego.lane - 1; lane <= ego.lane + 1; ++lane) {
    if (lane < 0 || lane >= scene.lane_count()) continue;
    for (Side side : {Side::kFront, Side::kRear}) {
      const std::optional<VehicleState> v = scene.neighbour(lane, side);
      if (!v) continue;
      const LaneFrameMotion m = on_lane(scene, reference_lane, *v);
      FieldSource& k = out.sources[static_cast<std::size_t>(out.count++)];
      k = {.id = v->id,
           .s = m.s,
           .r = m.r,
           .vs = m.vs,
           .vr = m.vr,
           .as = m.as - e.as,
           .ar = m.ar - e.ar};
      safe_distances(ego, *v, e.vs - m.vs, e.vr - m.vr, options, k);
    }
  }
}

double severity(const MotionGuidance& guidance, const Neighbours& neighbours,
                const RiskOptions& options, std::span<double> point_risk, int* worst) {
  if (neighbours.lane != guidance.frame.lane) {
    throw std::invalid_argument(
        "apf: neighbours gathered on lane " + std::to_string(neighbours.lane) +
        ", the guidance's frame is lane " + std::to_string(guidance.frame.lane));
  }
  const std::size_t g = guidance.points.size();
  if (!point_risk.empty() && point_risk.size() != g) {
    throw std::invalid_argument("apf: point_risk holds " + std::to_string(point_risk.size()) +
                                " values for " + std::to_string(g) + " points");
  }
  if (worst != nullptr) *worst = -1;
  if (g == 0) return 0;

  const bool literal = options.acceleration_term == AccelerationTerm::kLiteral;
  const double w1 = options.w1, w2 = 1 - options.w1;
  const double log_w1 = std::log(w1);  // the closing reading's weight when not closing
  const double clock = guidance.frame.time - neighbours.time;
  std::array<double, 6> share{};
  // exp(K_r (j - g)) for j = g, g-1, ..., 1: one exp, then one product per point.
  const double step = std::exp(-options.decay);
  double tail = 1;
  double sum = 0;
  for (std::size_t i = g; i-- > 0;) {
    const PathPoint& p = guidance.points[i];
    const double importance = 1 - tail;
    tail *= step;
    const double t = std::max(0.0, clock + p.time);
    const double ps = guidance.frame.s + p.x, pr = guidance.frame.r + p.y;
    double rho = 0;
    int arg = -1;
    if (literal) {
      for (int k = 0; k < neighbours.count; ++k) {
        const FieldSource& n = neighbours.sources[static_cast<std::size_t>(k)];
        const double ds = ps - (n.s + n.vs * t), dr = pr - (n.r + n.vr * t);
        const double q = ds * ds * n.inv_x2 + dr * dr * n.inv_y2;
        const double ds2 = n.as < 0 ? ds : 0, dr2 = n.ar < 0 ? dr : 0;
        const double q2 = ds2 * ds2 * n.inv_x2 + dr2 * dr2 * n.inv_y2;
        const double value = w1 * std::exp(-0.5 * q) + w2 * std::exp(-0.5 * q2);
        if (value > rho) {
          rho = value;
          arg = k;
        }
      }
    } else {
      // max_k c_k exp(-q_k / 2) = exp(max_k (ln c_k - q_k / 2)): one exp per point.
      double best = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < neighbours.count; ++k) {
        const FieldSource& n = neighbours.sources[static_cast<std::size_t>(k)];
        const double ds = ps - (n.s + n.vs * t), dr = pr - (n.r + n.vr * t);
        const double q = ds * ds * n.inv_x2 + dr * dr * n.inv_y2;
        const bool closing = n.as * ds + n.ar * dr > 0;  // Delta_a . (neighbour - point) < 0
        const double exponent = (closing ? 0.0 : log_w1) - 0.5 * q;
        if (exponent > best) {
          best = exponent;
          arg = k;
        }
      }
      if (arg >= 0) rho = std::exp(best);
    }
    const double term = importance * rho;
    if (!point_risk.empty()) point_risk[i] = term;
    if (arg >= 0) share[static_cast<std::size_t>(arg)] += term;
    sum += term;
  }
  if (worst != nullptr && sum > 0) {
    int best = 0;
    for (int k = 1; k < neighbours.count; ++k) {
      if (share[static_cast<std::size_t>(k)] > share[static_cast<std::size_t>(best)]) best = k;
    }
    *worst = neighbours.sources[static_cast<std::size_t>(best)].id;
  }
  return sum / static_cast<double>(g);
}

}  // namespace mthrl::apf
