#include "quintic_bvp.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "mthrl/guidance/quintic.hpp"

namespace mthrl::hybrid_quintic {
namespace {

using guidance::Quintic;
using guidance::QuinticConditions;
using guidance::solve_quintic;

// Conditions that exercise every coefficient: a tilted start, a curved start and a sloped end.
const QuinticConditions kCases[] = {
    {80.0, {0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}},
    {100.0, {0.0, std::tan(0.05), 0.0}, {-4.0, 0.0, 0.0}},
    {12.0, {0.3, -0.1, 0.01}, {1.5, 0.02, -0.003}},
    {250.0, {0.0, 0.02, 0.0}, {0.4, 0.0, 0.0}},
};

void expect_conditions(const Quintic& q, const QuinticConditions& c, double tol) {
  EXPECT_NEAR(q.y(0), c.start.y, tol);
  EXPECT_NEAR(q.slope(0), c.start.slope, tol);
  EXPECT_NEAR(q.second(0), c.start.second, tol);
  EXPECT_NEAR(q.y(c.length), c.end.y, tol);
  EXPECT_NEAR(q.slope(c.length), c.end.slope, tol);
  EXPECT_NEAR(q.second(c.length), c.end.second, tol);
}

double max_abs_curvature(const Quintic& q) {
  double worst = 0;
  for (int i = 0; i <= 1000; ++i)
    worst = std::max(worst, std::abs(q.curvature(q.length * i / 1000.0)));
  return worst;
}

TEST(GuidanceClosedForm, MeetsBoundaryConditionsTo1e9) {
  for (const QuinticConditions& c : kCases) expect_conditions(solve_quintic(c), c, 1e-9);
}

TEST(GuidanceClosedForm, MatchesAPivotedLuOfThe6x6System) {
  // Rows: y, dy/du, d2y/du2 at u = 0, then at u = 1.
  Eigen::Matrix<double, 6, 6> m;
  m << 1, 0, 0, 0, 0, 0,  //
      0, 1, 0, 0, 0, 0,   //
      0, 0, 2, 0, 0, 0,   //
      1, 1, 1, 1, 1, 1,   //
      0, 1, 2, 3, 4, 5,   //
      0, 0, 2, 6, 12, 20;
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(m);
  for (const QuinticConditions& c : kCases) {
    const double l = c.length;
    Eigen::Matrix<double, 6, 1> b;
    b << c.start.y, c.start.slope * l, c.start.second * l * l, c.end.y, c.end.slope * l,
        c.end.second * l * l;
    const Eigen::Matrix<double, 6, 1> oracle = lu.solve(b);
    const Quintic q = solve_quintic(c);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(q.a[i], oracle[i], 1e-12 * (1 + std::abs(oracle[i])));
  }
}

TEST(GuidanceClosedForm, RejectsNonFiniteOrEmptyConditions) {
  QuinticConditions c = kCases[0];
  c.end.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_quintic(c), std::invalid_argument);
  c = kCases[0];
  c.length = 0;
  EXPECT_THROW(solve_quintic(c), std::invalid_argument);
}

// Ceres solves from y = 0, so that the residuals alone must find the closed form.
BvpOptions from_scratch(double curvature_weight) {
  BvpOptions options;
  options.curvature_weight = curvature_weight;
  options.start = BvpStart::kStraight;
  return options;
}

TEST(GuidanceCeresBvp, MatchesClosedFormWithoutCurvatureResiduals) {
  for (const QuinticConditions& c : kCases) {
    const BvpResult r = solve_quintic_bvp(c, from_scratch(0));
    const Quintic oracle = solve_quintic(c);
    EXPECT_TRUE(r.solved_by_ceres);
    EXPECT_GT(r.iterations, 1);
    EXPECT_EQ(r.path.length, c.length);
    for (int m = 0; m < 6; ++m) EXPECT_NEAR(r.path.a[m], oracle.a[m], 1e-9) << "a" << m;
    for (int i = 0; i <= 50; ++i) {
      const double x = c.length * i / 50.0;
      EXPECT_NEAR(r.path.y(x), oracle.y(x), 1e-9);
    }
    expect_conditions(r.path, c, 1e-9);
  }
}

TEST(GuidanceCeresBvp, InactiveCurvatureBoundChangesNothing) {
  // A highway lane change: |kappa| stays far below 1 / R0 = 0.2.
  const QuinticConditions c = kCases[1];
  const Quintic oracle = solve_quintic(c);
  ASSERT_LT(max_abs_curvature(oracle), 0.01);
  const BvpResult solved = solve_quintic_bvp(c, from_scratch(10.0));
  EXPECT_TRUE(solved.solved_by_ceres);
  EXPECT_NEAR(solved.path.length, c.length, 1e-9);
  for (int m = 0; m < 6; ++m) EXPECT_NEAR(solved.path.a[m], oracle.a[m], 1e-9);
  // By default the zero-cost closed-form start is returned as it is.
  const BvpResult skipped = solve_quintic_bvp(c, BvpOptions{});
  EXPECT_FALSE(skipped.solved_by_ceres);
  EXPECT_EQ(skipped.path.a, oracle.a);
}

TEST(GuidanceCeresBvp, ActiveCurvatureBoundLengthensTheManoeuvre) {
  // A 4 m lane change in 8 m: the closed form turns much tighter than R0 = 5 m allows.
  const QuinticConditions c{8.0, {0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}};
  const Quintic oracle = solve_quintic(c);
  ASSERT_GT(max_abs_curvature(oracle), 0.3);

  const BvpResult r = solve_quintic_bvp(c, BvpOptions{});
  EXPECT_TRUE(r.solved_by_ceres);
  RecordProperty("iterations", r.iterations);
  RecordProperty("length", std::to_string(r.path.length));
  RecordProperty("kappa", std::to_string(max_abs_curvature(r.path)));
  EXPECT_GT(r.path.length, 9.0);
  EXPECT_LT(max_abs_curvature(r.path), 0.2 * 1.1);
  QuinticConditions at_solution = c;
  at_solution.length = r.path.length;
  expect_conditions(r.path, at_solution, 1e-4);
}

TEST(GuidanceCeresBvp, RejectsBadOptionsNamingTheField) {
  BvpOptions options;
  options.curvature_samples = 0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("curvature_samples"), std::string::npos) << error;
  EXPECT_THROW(solve_quintic_bvp(kCases[0], options), std::invalid_argument);
  QuinticConditions c = kCases[0];
  c.start.slope = std::numeric_limits<double>::infinity();
  EXPECT_THROW(solve_quintic_bvp(c, BvpOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::hybrid_quintic
