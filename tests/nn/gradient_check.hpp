#pragma once
// Finite-difference gradient checks in double precision, after Ceres' GradientChecker: the
// analytic gradient of a weighted sum of a graph's output is compared, entry by entry, with
// central differences, and a failure names the input, the entry and both values.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "mthrl/nn/ops.hpp"
#include "mthrl/rl/rng.hpp"
#include "random_matrix.hpp"

namespace mthrl::nn::testing {

using TapeD = BasicTape<double>;
using VarD = BasicVar<double>;
using MatrixD = MatrixR<double>;
using ParameterD = BasicParameter<double>;

// Builds the graph under test from the inputs (one Var per checked parameter, in order).
using Graph = std::function<VarD(const std::vector<VarD>& inputs)>;

// Checks d/d(inputs) of sum(graph(inputs) .* weights) for random fixed weights. Relative
// tolerance `tolerance`, absolute 1e-8 (central differences with h = 1e-6 are accurate to
// about 1e-9 on these O(1) values).
inline void expect_gradients_match(const std::vector<ParameterD*>& inputs, const Graph& graph,
                                   double tolerance = 1e-6) {
  TapeD tape;
  const auto record = [&] {
    tape.clear();
    std::vector<VarD> vars;
    for (ParameterD* p : inputs) vars.push_back(tape.param(*p));
    return graph(vars);
  };
  const VarD out = record();
  rl::Rng rng(99);
  const MatrixD weights = random_matrix<double>(out.rows(), out.cols(), rng);
  for (ParameterD* p : inputs) p->zero_grad();
  tape.backward(out, weights);
  std::vector<MatrixD> analytic;
  for (ParameterD* p : inputs) analytic.push_back(p->grad);

  const auto objective = [&] { return record().value().cwiseProduct(weights).sum(); };
  constexpr double h = 1e-6;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    MatrixD& value = inputs[k]->value;
    for (Eigen::Index e = 0; e < value.size(); ++e) {
      const double original = value.data()[e];
      value.data()[e] = original + h;
      const double plus = objective();
      value.data()[e] = original - h;
      const double minus = objective();
      value.data()[e] = original;
      const double numeric = (plus - minus) / (2 * h);
      const double exact = analytic[k].data()[e];
      EXPECT_LE(std::abs(exact - numeric), 1e-8 + tolerance * std::abs(numeric))
          << "input " << k << " ('" << inputs[k]->name << "') entry " << e << ": analytic " << exact
          << ", finite difference " << numeric;
    }
  }
}

}  // namespace mthrl::nn::testing
