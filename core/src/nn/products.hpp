#pragma once
// The three matrix products of a layer, out += a b, out += a^T b and out += a b^T, on row-major
// maps. Wide products go to Eigen's GEMM. Narrow ones (a few output columns, as in Q-value and
// action heads, or a few columns summed over) are 2-4x faster as matrix-vector products or row
// updates: GEMM would pack whole panels for them.

#include "mthrl/nn/matrix.hpp"

namespace mthrl::nn::detail {

inline constexpr Eigen::Index kNarrowColumns = 4;

// out += a b.
template <typename T>
void add_product(MatrixMap<T> out, ConstMatrixMap<T> a, ConstMatrixMap<T> b) {
  if (b.cols() > kNarrowColumns) {
    out.noalias() += a * b;
    return;
  }
  for (Eigen::Index j = 0; j < b.cols(); ++j) out.col(j).noalias() += a * b.col(j);
}

// out += a^T b (the weight gradient x^T dz).
template <typename T>
void add_transposed_product(MatrixMap<T> out, ConstMatrixMap<T> a, ConstMatrixMap<T> b) {
  if (b.cols() > kNarrowColumns) {
    out.noalias() += a.transpose() * b;
    return;
  }
  for (Eigen::Index j = 0; j < b.cols(); ++j) out.col(j).noalias() += a.transpose() * b.col(j);
}

// out += a b^T (the input gradient dz w^T). For a narrow a, `staging` receives b^T so that each
// row of out is a sum of a few contiguous rows.
template <typename T>
void add_product_transposed(MatrixMap<T> out, ConstMatrixMap<T> a, ConstMatrixMap<T> b,
                            MatrixR<T>& staging) {
  if (a.cols() > kNarrowColumns) {
    out.noalias() += a * b.transpose();
    return;
  }
  staging = b.transpose();
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j) out.row(i) += a(i, j) * staging.row(j);
  }
}

}  // namespace mthrl::nn::detail
