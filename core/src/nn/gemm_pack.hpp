#pragma once
// Packing of the right-hand operand of the layer products (gemm.hpp) into panels: panel p holds
// op(B)(k, p * kTileCols + c) at k * kTileCols + c, so that the micro-kernel reads each depth
// step's two vectors from one contiguous, aligned place. Columns past n are zero.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <utility>

#include "gemm_kernel.hpp"
#include "mthrl/nn/matrix.hpp"

namespace mthrl::nn::detail::gemm {

// op(B) as a depth x n matrix: B itself (row-major, depth x n) or, when `transposed`, the
// transpose of a row-major n x depth matrix (the weights w in the input gradient dz w^T).
template <typename T>
struct BOperand {
  const T* data;
  std::ptrdiff_t stride;
  bool transposed;
};

// One stage of an in-register transpose of kLanes vectors: for each pair of rows H apart, the
// low (or high) blocks of H lanes of both, interleaved. Stages H = kLanes/2, ..., 2, 1 transpose.
template <typename T, int H, bool kHigh, std::size_t... lane>
typename Simd<T>::Vector interleave_blocks(typename Simd<T>::Vector a, typename Simd<T>::Vector b,
                                           std::index_sequence<lane...>) {
  constexpr int kLanes = Simd<T>::kLanes;
  return __builtin_shufflevector(
      a, b,
      ((lane & H) == 0 ? int(lane) + (kHigh ? H : 0) : kLanes + int(lane) - (kHigh ? 0 : H))...);
}

template <typename T, int H = Simd<T>::kLanes / 2>
void transpose_in_registers(typename Simd<T>::Vector (&rows)[Simd<T>::kLanes]) {
  constexpr auto lanes = std::make_index_sequence<Simd<T>::kLanes>();
  for (int i = 0; i < Simd<T>::kLanes; ++i) {
    if ((i & H) != 0) continue;
    const auto low = interleave_blocks<T, H, false>(rows[i], rows[i + H], lanes);
    const auto high = interleave_blocks<T, H, true>(rows[i], rows[i + H], lanes);
    rows[i] = low;
    rows[i + H] = high;
  }
  if constexpr (H > 1) transpose_in_registers<T, H / 2>(rows);
}

// Columns [c0, c0 + cols) of a panel from rows of the stored n x depth matrix (op(B) = B^T):
// square tiles of kLanes x kLanes are transposed in registers, the edges one value at a time.
template <typename T>
void pack_transposed(const T* rows, std::ptrdiff_t stride, int depth, int cols, T* panel) {
  using S = Simd<T>;
  constexpr int kLanes = S::kLanes;
  constexpr int kCols = S::kTileCols;
  int c = 0;
  for (; c + kLanes <= cols; c += kLanes) {
    int k = 0;
    for (; k + kLanes <= depth; k += kLanes) {
      typename S::Vector tile[kLanes];
      for (int r = 0; r < kLanes; ++r) tile[r] = S::load(rows + (c + r) * stride + k);
      transpose_in_registers<T>(tile);
      for (int r = 0; r < kLanes; ++r) S::store(panel + (k + r) * kCols + c, tile[r]);
    }
    for (; k < depth; ++k) {
      for (int r = 0; r < kLanes; ++r) panel[k * kCols + c + r] = rows[(c + r) * stride + k];
    }
  }
  for (; c < cols; ++c) {
    for (int k = 0; k < depth; ++k) panel[k * kCols + c] = rows[c * stride + k];
  }
}

// Packs op(B) (depth x n) into panels in `buffer`; returns the first panel, aligned to a vector.
template <typename T>
const T* pack_panels(BOperand<T> b, int depth, int n, MatrixR<T>& buffer) {
  using S = Simd<T>;
  constexpr int kCols = S::kTileCols;
  constexpr int kAlign = S::kLanes;
  const int panels = (n + kCols - 1) / kCols;
  const Eigen::Index size = static_cast<Eigen::Index>(panels) * depth * kCols;
  if (buffer.size() < size + kAlign) buffer.resize(1, size + kAlign);
  T* base = buffer.data();
  base += (kAlign - reinterpret_cast<std::uintptr_t>(base) / sizeof(T) % kAlign) % kAlign;
  for (int p = 0; p < panels; ++p) {
    T* panel = base + static_cast<Eigen::Index>(p) * depth * kCols;
    const int j0 = p * kCols;
    const int cols = std::min(kCols, n - j0);
    if (cols < kCols) std::fill(panel, panel + static_cast<Eigen::Index>(depth) * kCols, T(0));
    if (b.transposed) {
      pack_transposed(b.data + j0 * b.stride, b.stride, depth, cols, panel);
    } else if (cols == kCols) {
      for (int k = 0; k < depth; ++k) {
        const T* row = b.data + k * b.stride + j0;
        S::store(panel + k * kCols, S::load(row));
        S::store(panel + k * kCols + S::kLanes, S::load(row + S::kLanes));
      }
    } else {
      for (int k = 0; k < depth; ++k) {
        std::copy_n(b.data + k * b.stride + j0, cols, panel + k * kCols);
      }
    }
  }
  return base;
}

}  // namespace mthrl::nn::detail::gemm
