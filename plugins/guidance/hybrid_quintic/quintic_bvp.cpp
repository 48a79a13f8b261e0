#include "quintic_bvp.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mthrl::hybrid_quintic {

bool BvpOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* field, double value, const char* limit) {
    *error = std::string(field) + " = " + std::to_string(value) + ", must be " + limit;
    return false;
  };
  if (!(boundary_weight > 0)) return fail("boundary_weight", boundary_weight, "> 0");
  if (!(length_weight > 0)) return fail("length_weight", length_weight, "> 0");
  if (!(curvature_weight >= 0)) return fail("curvature_weight", curvature_weight, ">= 0");
  if (!(min_turning_radius > 0)) return fail("min_turning_radius", min_turning_radius, "> 0");
  if (curvature_samples < 1) return fail("curvature_samples", curvature_samples, ">= 1");
  if (!(min_length > 0)) return fail("min_length", min_length, "> 0");
  if (max_iterations < 1) return fail("max_iterations", max_iterations, ">= 1");
  return true;
}

namespace {

// The six boundary conditions in u-form, scaled to metres.
struct BoundaryCost {
  guidance::QuinticConditions c;
  double weight;

  template <class T>
  bool operator()(const T* a, const T* length, T* r) const {
    const T& l = length[0];
    const T zero(0.0), one(1.0);
    r[0] = guidance::quintic_u0(a, zero) - c.start.y;
    r[1] = guidance::quintic_u1(a, zero) - l * c.start.slope;
    r[2] = guidance::quintic_u2(a, zero) - l * l * c.start.second;
    r[3] = guidance::quintic_u0(a, one) - c.end.y;
    r[4] = guidance::quintic_u1(a, one) - l * c.end.slope;
    r[5] = guidance::quintic_u2(a, one) - l * l * c.end.second;
    for (int i = 0; i < 6; ++i) r[i] *= weight;
    return true;
  }
};

struct LengthCost {
  double requested;
  double weight;

  template <class T>
  bool operator()(const T* length, T* r) const {
    r[0] = weight * (length[0] - requested);
    return true;
  }
};

// |kappa| - 1 / R0 at u on the path (a, l); w^1.5 is written without pow(). Shared by the cost
// (T = Jet) and the checks below (T = double), so that both see the same number.
template <class T>
T curvature_excess(const T* a, const T& l, double u, double radius) {
  using std::abs;
  using std::sqrt;
  const T slope = guidance::quintic_u1(a, T(u)) / l;
  const T second = guidance::quintic_u2(a, T(u)) / (l * l);
  const T w = 1.0 + slope * slope;
  return abs(second / (w * sqrt(w))) - 1.0 / radius;
}

// Hinges on the excess of |kappa| over 1 / R0 at u = i / samples, i = 0..samples, made
// dimensionless by R0.
struct CurvatureCost {
  int samples;
  double radius;
  double weight;

  double u(int i) const { return static_cast<double>(i) / samples; }

  template <class T>
  bool operator()(const T* a, const T* length, T* r) const {
    for (int i = 0; i <= samples; ++i) {
      const T excess = curvature_excess(a, length[0], u(i), radius);
      r[i] = excess > T(0.0) ? weight * radius * excess : T(0.0);
    }
    return true;
  }
};

// The largest |kappa| of the path (a, length) at the cost's sample points.
double peak_curvature(const CurvatureCost& cost, const double* a, double length) {
  double peak = -1.0 / cost.radius;
  for (int i = 0; i <= cost.samples; ++i) {
    peak = std::max(peak, curvature_excess(a, length, cost.u(i), cost.radius));
  }
  return peak + 1.0 / cost.radius;
}

// True when no curvature residual is active at (a, length). As |kappa| <= |d2y/dx2|, a path whose
// |d2y/du2| stays within L^2 / R0 at every sample passes without a division or square root (the
// common case); only the others are checked in full.
bool curvature_feasible(const CurvatureCost& cost, const double* a, double length) {
  const double limit = length * length / cost.radius;
  bool within = true;
  for (int i = 0; i <= cost.samples; ++i) {
    within &= std::abs(guidance::quintic_u2(a, cost.u(i))) <= limit;
  }
  if (within) return true;
  for (int i = 0; i <= cost.samples; ++i) {
    if (curvature_excess(a, length, cost.u(i), cost.radius) > 0) return false;
  }
  return true;
}

}  // namespace

BvpResult solve_quintic_bvp(const guidance::QuinticConditions& conditions,
                            const BvpOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("BvpOptions: " + error);
  // The closed form checks the conditions for finiteness and a positive length; it is the start
  // too unless min_length lengthens the path.
  const guidance::Quintic closed = guidance::solve_quintic(conditions);

  const double requested = std::max(conditions.length, options.min_length);
  double length = requested;
  double a[6] = {0, 0, 0, 0, 0, 0};
  auto start_from_closed_form = [&](double at_length) {
    guidance::QuinticConditions start = conditions;
    start.length = length = at_length;
    const guidance::Quintic q =
        at_length == conditions.length ? closed : guidance::solve_quintic(start);
    std::copy(q.a.begin(), q.a.end(), a);
  };
  if (options.start == BvpStart::kClosedForm) start_from_closed_form(requested);
  const CurvatureCost curvature{options.curvature_samples, options.min_turning_radius,
                                options.curvature_weight};
  const bool feasible = options.curvature_weight == 0 || curvature_feasible(curvature, a, length);
  if (options.start == BvpStart::kClosedForm && options.skip_feasible_start && feasible) {
    BvpResult start;
    start.path.length = length;
    std::copy(a, a + 6, start.path.a.begin());
    return start;
  }
  if (options.start == BvpStart::kClosedForm && !feasible) {
    // A lane change's curvature falls with 1/L^2: start where the closed form just meets the
    // bound, next to the optimum, rather than at the too-tight requested length.
    const double peak = peak_curvature(curvature, a, length);
    start_from_closed_form(length * std::sqrt(peak * options.min_turning_radius));
  }

  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BoundaryCost, 6, 6, 1>(
                               new BoundaryCost{conditions, options.boundary_weight}),
                           nullptr, a, &length);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LengthCost, 1, 1>(
                               new LengthCost{requested, options.length_weight}),
                           nullptr, &length);
  if (options.curvature_weight > 0) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CurvatureCost, ceres::DYNAMIC, 6, 1>(
                                 new CurvatureCost(curvature), options.curvature_samples + 1),
                             nullptr, a, &length);
    problem.SetParameterLowerBound(&length, 0, options.min_length);
  } else {
    problem.SetParameterBlockConstant(&length);
  }

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  bool finite = std::isfinite(length) && length > 0;
  for (double v : a) finite = finite && std::isfinite(v);
  if (!summary.IsSolutionUsable() || !finite) {
    throw std::runtime_error("quintic BVP: no usable solution: " + summary.message);
  }
  BvpResult result;
  result.path.length = length;
  std::copy(a, a + 6, result.path.a.begin());
  result.solved_by_ceres = true;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.final_cost = summary.final_cost;
  return result;
}

}  // namespace mthrl::hybrid_quintic
