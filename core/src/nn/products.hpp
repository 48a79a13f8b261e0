#pragma once
// The three matrix products of a layer, out = or += a b (with the forward's bias and activation),
// a^T b and a b^T, on row-major maps. Wide products go to the project's GEMM (gemm.hpp). Narrow
// ones (a few output columns, as in Q-value and action heads) would pack whole panels for little
// work; they are 2-4x faster as matrix-vector products or as passes over the rows of the big
// operand.

#include "gemm.hpp"
#include "mthrl/nn/matrix.hpp"

namespace mthrl::nn::detail {

inline constexpr Eigen::Index kNarrowColumns = 4;

// out = a b (+= when e.accumulate), plus e's bias row, then e's activation. For a narrow b,
// `staging` receives b^T so that each output is a contiguous dot.
template <typename T>
void product(MatrixMap<T> out, ConstMatrixMap<T> a, ConstMatrixMap<T> b, const gemm::Epilogue<T>& e,
             MatrixR<T>& staging) {
  if (a.rows() == 1 && b.cols() > kNarrowColumns) {
    // One row (acting on one observation): the GEMM would copy all of b into panels for a single
    // pass over it; Eigen's matrix-vector product reads b in place (2.2 instead of 5.1 us for a
    // [69, 256, 128, 2] actor).
    if (e.accumulate) {
      out.noalias() += a * b;
    } else {
      out.noalias() = a * b;
    }
    if (e.bias != nullptr) out.row(0) += ConstMatrixMap<T>(e.bias, 1, b.cols());
    activate_in_place(out.data(), b.cols(), e.activation, e.slope);
    return;
  }
  if (b.cols() > kNarrowColumns) {
    gemm::multiply<T, gemm::ALayout::kRows>(
        static_cast<int>(a.rows()), static_cast<int>(b.cols()), static_cast<int>(a.cols()),
        a.data(), a.cols(), {b.data(), b.cols(), false}, out.data(), out.cols(), e, staging);
    return;
  }
  staging = b.transpose();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      T sum = a.row(i).dot(staging.row(j));
      if (e.bias != nullptr) sum += e.bias[j];
      out(i, j) = e.accumulate ? out(i, j) + sum : sum;
    }
    activate_in_place(out.data() + i * out.cols(), b.cols(), e.activation, e.slope);
  }
}

// out = a^T b (the weight gradient x^T dz), or += when `accumulate`. For a narrow b, one
// matrix-vector product per column: measured faster than a fused pass that updates every
// column's row of a^T b per row of a.
template <typename T>
void transposed_product(MatrixMap<T> out, bool accumulate, ConstMatrixMap<T> a, ConstMatrixMap<T> b,
                        MatrixR<T>& staging) {
  if (b.cols() > kNarrowColumns) {
    gemm::multiply<T, gemm::ALayout::kColumns>(
        static_cast<int>(a.cols()), static_cast<int>(b.cols()), static_cast<int>(a.rows()),
        a.data(), a.cols(), {b.data(), b.cols(), false}, out.data(), out.cols(),
        {.accumulate = accumulate}, staging);
    return;
  }
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    if (accumulate) {
      out.col(j).noalias() += a.transpose() * b.col(j);
    } else {
      out.col(j).noalias() = a.transpose() * b.col(j);
    }
  }
}

// out = a b^T (the input gradient dz w^T), or += when `accumulate`. For a narrow a, `staging`
// receives b^T so that each row of out is a sum of a few contiguous rows.
template <typename T>
void product_transposed(MatrixMap<T> out, bool accumulate, ConstMatrixMap<T> a, ConstMatrixMap<T> b,
                        MatrixR<T>& staging) {
  if (a.cols() > kNarrowColumns) {
    gemm::multiply<T, gemm::ALayout::kRows>(static_cast<int>(a.rows()), static_cast<int>(b.rows()),
                                            static_cast<int>(a.cols()), a.data(), a.cols(),
                                            {b.data(), b.cols(), true}, out.data(), out.cols(),
                                            {.accumulate = accumulate}, staging);
    return;
  }
  if (!accumulate && a.cols() == 0) {
    out.setZero();
    return;
  }
  staging = b.transpose();
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    if (!accumulate) out.row(i) = a(i, 0) * staging.row(0);
    for (Eigen::Index j = accumulate ? 0 : 1; j < a.cols(); ++j) {
      out.row(i) += a(i, j) * staging.row(j);
    }
  }
}

}  // namespace mthrl::nn::detail
