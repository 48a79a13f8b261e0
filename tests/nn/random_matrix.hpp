#pragma once
// Seeded test data: a matrix of uniform entries, filled row by row.

#include <random>

#include "mthrl/nn/matrix.hpp"

namespace mthrl::nn::testing {

template <typename T = float>
MatrixR<T> random_matrix(int rows, int cols, std::mt19937_64& rng, double lo = -1, double hi = 1) {
  std::uniform_real_distribution<double> u(lo, hi);
  MatrixR<T> m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = static_cast<T>(u(rng));
  }
  return m;
}

}  // namespace mthrl::nn::testing
