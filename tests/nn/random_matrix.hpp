#pragma once
// Seeded test data: a matrix of uniform entries, filled row by row.

#include "mthrl/nn/matrix.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::nn::testing {

template <typename T = float>
MatrixR<T> random_matrix(int rows, int cols, rl::Rng& rng, double lo = -1, double hi = 1) {
  MatrixR<T> m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = static_cast<T>(rng.uniform(lo, hi));
  }
  return m;
}

}  // namespace mthrl::nn::testing
