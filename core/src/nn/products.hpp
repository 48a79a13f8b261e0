#pragma once
// The three matrix products of a layer, out += a b, out += a^T b and out (+)= a b^T, on row-major
// maps. Wide products go to Eigen's GEMM. Narrow ones (a few output columns, as in Q-value and
// action heads) would make GEMM pack whole panels for little work; they are 2-4x faster as
// matrix-vector products or as passes over the rows of the big operand.

#include "mthrl/nn/matrix.hpp"
#include "transpose.hpp"

namespace mthrl::nn::detail {

inline constexpr Eigen::Index kNarrowColumns = 4;

// out += a b. For a narrow b, `staging` receives b^T so that each output is a contiguous dot.
template <typename T>
void add_product(MatrixMap<T> out, ConstMatrixMap<T> a, ConstMatrixMap<T> b, MatrixR<T>& staging) {
  if (b.cols() > kNarrowColumns) {
    out.noalias() += a * b;
    return;
  }
  staging = b.transpose();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < b.cols(); ++j) out(i, j) += a.row(i).dot(staging.row(j));
  }
}

// out += a^T b (the weight gradient x^T dz). For a narrow b, one matrix-vector product per
// column: measured faster than a fused pass that updates every column's row of a^T b per row of a.
template <typename T>
void add_transposed_product(MatrixMap<T> out, ConstMatrixMap<T> a, ConstMatrixMap<T> b,
                            MatrixR<T>& staging) {
  if (b.cols() > kNarrowColumns) {
    transpose_into(a, staging);
    out.noalias() += staging * b;
    return;
  }
  for (Eigen::Index j = 0; j < b.cols(); ++j) out.col(j).noalias() += a.transpose() * b.col(j);
}

// out = a b^T when `assign`, else out += a b^T (the input gradient dz w^T). For a narrow a,
// `staging` receives b^T so that each row of out is a sum of a few contiguous rows.
template <typename T>
void add_product_transposed(MatrixMap<T> out, bool assign, ConstMatrixMap<T> a, ConstMatrixMap<T> b,
                            MatrixR<T>& staging) {
  if (a.cols() > kNarrowColumns) {
    if (assign) {
      out.noalias() = a * b.transpose();
    } else {
      out.noalias() += a * b.transpose();
    }
    return;
  }
  if (assign && a.cols() == 0) {
    out.setZero();
    return;
  }
  staging = b.transpose();
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    if (assign) out.row(i) = a(i, 0) * staging.row(0);
    for (Eigen::Index j = assign ? 1 : 0; j < a.cols(); ++j) out.row(i) += a(i, j) * staging.row(j);
  }
}

}  // namespace mthrl::nn::detail
