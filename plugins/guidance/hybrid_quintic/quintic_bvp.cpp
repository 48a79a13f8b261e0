#include "quintic_bvp.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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
  tracking::QuinticConditions c;
  double weight;

  template <class T>
  bool operator()(const T* a, const T* length, T* r) const {
    const T& l = length[0];
    const T zero(0.0), one(1.0);
    r[0] = tracking::quintic_u0(a, zero) - c.start.y;
    r[1] = tracking::quintic_u1(a, zero) - l * c.start.slope;
    r[2] = tracking::quintic_u2(a, zero) - l * l * c.start.second;
    r[3] = tracking::quintic_u0(a, one) - c.end.y;
    r[4] = tracking::quintic_u1(a, one) - l * c.end.slope;
    r[5] = tracking::quintic_u2(a, one) - l * l * c.end.second;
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

// Hinges on the excess of |kappa| over 1 / R0 at u = i / samples, i = 0..samples, made
// dimensionless by R0.
struct CurvatureCost {
  int samples;
  double radius;
  double weight;

  template <class T>
  bool operator()(const T* a, const T* length, T* r) const {
    const T& l = length[0];
    for (int i = 0; i <= samples; ++i) {
      const T u(static_cast<double>(i) / samples);
      const T slope = tracking::quintic_u1(a, u) / l;
      const T second = tracking::quintic_u2(a, u) / (l * l);
      const T w = 1.0 + slope * slope;
      const T excess = abs(second / (w * sqrt(w))) - 1.0 / radius;  // w^1.5 without pow()
      r[i] = excess > T(0.0) ? weight * radius * excess : T(0.0);
    }
    return true;
  }
};

// The largest |kappa| of the path (a, length) at the cost's sample points.
double peak_curvature(const CurvatureCost& cost, const double* a, double length) {
  double peak = 0;
  for (int i = 0; i <= cost.samples; ++i) {
    const double u = static_cast<double>(i) / cost.samples;
    const double slope = tracking::quintic_u1(a, u) / length;
    const double w = 1.0 + slope * slope;
    peak = std::max(peak,
                    std::abs(tracking::quintic_u2(a, u) / (length * length)) / (w * std::sqrt(w)));
  }
  return peak;
}

// True when no curvature residual is active at (a, length).
bool curvature_feasible(const CurvatureCost& cost, const double* a, double length) {
  std::vector<double> r(cost.samples + 1);
  cost(a, &length, r.data());
  return std::all_of(r.begin(), r.end(), [](double v) { return v == 0.0; });
}

}  // namespace

BvpResult solve_quintic_bvp(const tracking::QuinticConditions& conditions,
                            const BvpOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("BvpOptions: " + error);
  // The closed form checks the conditions for finiteness and a positive length.
  tracking::solve_quintic(conditions);

  const double requested = std::max(conditions.length, options.min_length);
  double length = requested;
  double a[6] = {0, 0, 0, 0, 0, 0};
  auto start_from_closed_form = [&](double at_length) {
    tracking::QuinticConditions start = conditions;
    start.length = length = at_length;
    const tracking::Quintic q = tracking::solve_quintic(start);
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
