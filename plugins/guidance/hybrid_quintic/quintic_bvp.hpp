#pragma once
// The path of the hybrid guidance as a boundary-value problem solved with Ceres.
//
// Unknowns: the six coefficients a of the quintic in u = x / L (see mthrl/guidance/quintic.hpp)
// and the length L. Residuals, each an autodiff cost function:
//   - boundary: the six conditions y, L dy/dx, L^2 d2y/dx2 at u = 0 and u = 1, in metres, times
//     boundary_weight;
//   - length: (L - L_requested) times length_weight, in metres;
//   - curvature (soft, only when curvature_weight > 0): at curvature_samples + 1 points
//     u = i / curvature_samples, curvature_weight * R0 * max(0, |kappa(u)| - 1 / R0).
// Without an active curvature residual the problem is linear with a zero-cost solution: L stays
// the requested length and a equals the closed-form solve (guidance::solve_quintic), which the
// tests use as the oracle. When the curvature bound from the minimum turning radius R0 is
// violated, the solver lengthens the path instead, and the boundary conditions then hold to
// about |curvature residual| / boundary_weight^2.
//
// Cost. The solver starts from the closed-form solution at the requested length. When every
// curvature residual is zero there (the common case at highway speeds), that start is the global
// minimum (cost 0), and with skip_feasible_start the solve returns it without running Ceres:
// a build then costs about a microsecond instead of tens (bench/guidance).

#include <string>

#include "mthrl/guidance/quintic.hpp"

namespace mthrl::hybrid_quintic {

enum class BvpStart {
  kClosedForm,  // the closed-form solution at the requested length
  kStraight,    // y = 0 (tests: makes Ceres do the whole solve)
};

struct BvpOptions {
  double boundary_weight = 1e3;
  double length_weight = 1.0;
  double curvature_weight = 10.0;   // 0 turns the curvature residuals off
  double min_turning_radius = 5.0;  // R0 [m]
  int curvature_samples = 16;
  double min_length = 1.0;  // lower bound on L [m]
  int max_iterations = 50;
  BvpStart start = BvpStart::kClosedForm;
  bool skip_feasible_start = true;  // return a zero-cost closed-form start without Ceres

  // True when every field is usable; otherwise names the first bad field, its value and limit.
  bool IsValid(std::string* error) const;
};

struct BvpResult {
  guidance::Quintic path;
  bool solved_by_ceres = false;
  int iterations = 0;
  double final_cost = 0;
};

// Solves the BVP for `conditions` (conditions.length is the requested L). Throws
// std::invalid_argument for invalid options or non-finite conditions and std::runtime_error when
// Ceres returns no usable solution.
BvpResult solve_quintic_bvp(const guidance::QuinticConditions& conditions,
                            const BvpOptions& options);

}  // namespace mthrl::hybrid_quintic
