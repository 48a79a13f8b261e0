#pragma once
// Matrix types of the nn library. Batched data is row-major float32 with one sample per row: a
// batch of 256 states of 42 features is a 256x42 matrix. Every class and op is a template on the
// scalar type; float is what networks use, double exists so that gradients can be checked
// against finite differences to tight tolerances.

#include <Eigen/Core>

namespace mthrl::nn {

template <typename T>
using MatrixR = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <typename T>
using MatrixMap = Eigen::Map<MatrixR<T>>;
template <typename T>
using ConstMatrixMap = Eigen::Map<const MatrixR<T>>;
// Accepts any row-major matrix, map or block without a copy (other expressions are evaluated).
template <typename T>
using ConstMatrixRef = Eigen::Ref<const MatrixR<T>>;
// A writable row-major matrix or block of one (rows of a buffer, say), without a copy.
template <typename T>
using MatrixRef = Eigen::Ref<MatrixR<T>>;

using Matrix = MatrixR<float>;
// One integer per row: the option taken (gather), the argmax of a row.
using Indices = Eigen::VectorXi;

}  // namespace mthrl::nn
