#pragma once
// The APF risk severity K of a guidance (the paper's Eq. 21-22), as plain functions of the scene's
// neighbours, so that the safety module, its tests and its bench share one computation.
//
//   Neighbours n;
//   gather_neighbours(scene, guidance.frame.lane, options, n);   // once per scene
//   double k = severity(guidance, n, options);                   // per guidance
//
// Frames. Everything is expressed in the Frenet frame of the guidance's reference lane (s along
// it, r lateral): point j of the guidance is at (frame.s + x_j, frame.r + y_j), and neighbour k is
// predicted at constant velocity to the point's time, (s_k + v_s t_j, r_k + v_r t_j), which is
// DrivingScene::predict() on a straight road. t_j counts from the scene's time (a point's own time
// counts from the guidance's last update).
//
// Eq. 22, with Delta = point - neighbour, B = diag(X_s^2, Y_s^2) and q = Delta B^-1 Delta^T:
//   X_s = (L_e + L_k)/2 + v_e T_safe + dv_s^2 / (2 a_max),   Y_s = (W_e + W_k)/2 + dv_r^2 / (2
//   a_max) closing reading (default):  rho = (w1 + w2 [closing]) exp(-q / 2), where [closing] is 1
//   while
//       the neighbour's acceleration relative to the ego points towards the point (it closes the
//       gap): Delta_a . (neighbour - point) < 0;
//   literal reading:  rho = w1 exp(-q / 2) + w2 exp(-q_2 / 2), q_2 of P_2 = (Delta_s [Delta_a_s <
//   0],
//       Delta_r [Delta_a_r < 0]); with both indicators 0, exp(0) = 1 adds w2 at any distance.
// Eq. 21:  K = (1/g) sum_j I_j max_k rho_j^k,  I_j = 1 - exp(K_r (j - g)),  j = 1..g,
// so K lies in [0, 1): the last point has no weight, and absent neighbours contribute nothing.

#include <array>
#include <span>

#include "mthrl/guidance.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::apf {

enum class AccelerationTerm { kClosing, kLiteral };

struct RiskOptions {
  double w1 = 0.7;                // weight of the position term; w2 = 1 - w1
  double decay = 0.2;             // K_r of the importance I_j
  double safe_time = 1.0;         // T_safe in X_s [s] (the prototype's range: 0-2 s)
  double max_deceleration = 3.0;  // a_max in X_s and Y_s [m/s^2]
  AccelerationTerm acceleration_term = AccelerationTerm::kClosing;  // the reading of P_2
};

// A neighbour as the field sees it, on the reference lane's frame.
struct FieldSource {
  int id = -1;
  double s = 0, r = 0;            // position [m]
  double vs = 0, vr = 0;          // velocity [m/s]
  double as = 0, ar = 0;          // acceleration relative to the ego's [m/s^2]
  double inv_x2 = 0, inv_y2 = 0;  // 1 / X_s^2, 1 / Y_s^2
};

// The (up to) six neighbours of Eq. 19: front and rear in the ego's lane and the lanes beside it.
struct Neighbours {
  int lane = -1;    // the reference lane they are expressed on
  double time = 0;  // the scene's time
  int count = 0;    // sources[0..count)
  std::array<FieldSource, 6> sources{};
};

// The neighbours of `scene`'s ego, expressed on `reference_lane`, written over `out`.
void gather_neighbours(const DrivingScene& scene, int reference_lane, const RiskOptions& options,
                       Neighbours& out);

// K of `guidance` against `neighbours` (gathered on guidance.frame.lane: else
// std::invalid_argument). When point_risk is not empty it receives I_j max_k rho_j^k per point
// (its size must be the guidance's point count), and *worst, when given, the id of the neighbour
// with the largest share of K (-1 when K is 0). A guidance without points has K = 0.
double severity(const MotionGuidance& guidance, const Neighbours& neighbours,
                const RiskOptions& options, std::span<double> point_risk = {},
                int* worst = nullptr);

}  // namespace mthrl::apf
