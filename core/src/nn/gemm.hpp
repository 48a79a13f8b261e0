#pragma once
// The project's own GEMM for the layer products: C (m x n, row-major) = or += op(A) op(B), with
// an optional bias row and activation applied to the result as it is written (the forward pass
// of a fused linear layer, with no separate pass over its output). op(A) is A or A^T read in
// place (the weight gradient x^T dz needs no transpose of x); op(B) is packed into contiguous
// panels of kTileCols columns, zero-padded at the right edge, each of which stays in L1 while
// every row tile of C runs over it. The layer sizes (at most a few hundred) keep all operands in
// L2, so there is no further cache blocking. The summation order is fixed: results are
// bit-identical run to run.

#include <Eigen/Core>
#include <algorithm>

#include "activation_kernels.hpp"
#include "gemm_kernel.hpp"
#include "gemm_pack.hpp"
#include "mthrl/nn/activation.hpp"
#include "mthrl/nn/matrix.hpp"

namespace mthrl::nn::detail::gemm {

// What the product does with C.
template <typename T>
struct Epilogue {
  bool accumulate = false;  // C += product, else C = product
  const T* bias = nullptr;  // 1 x n, added to every row when set
  Activation activation = Activation::kIdentity;
  T slope = 0;  // of kLeakyRelu
};

// Writes one tile (`Rows` x `cols` at `c`) through the epilogue. ReLU and leaky ReLU are applied
// in registers; the other activations run on the tile's rows right after they are stored, while
// they are in L1.
template <typename T, int Rows>
inline void store_tile(const typename Simd<T>::Vector (&acc)[Rows][2], T* c, std::ptrdiff_t ldc,
                       int cols, const T* bias, const Epilogue<T>& e) {
  using S = Simd<T>;
  using V = typename S::Vector;
  constexpr int kCols = S::kTileCols;
  const bool full = cols == kCols;
  V bias0{}, bias1{};
  if (bias != nullptr) {
    T padded[kCols] = {};
    std::copy_n(bias, cols, padded);
    bias0 = S::load(padded);
    bias1 = S::load(padded + S::kLanes);
  }
  const bool relu = e.activation == Activation::kRelu;
  const bool leaky = e.activation == Activation::kLeakyRelu;
  for (int r = 0; r < Rows; ++r) {
    T* out = c + r * ldc;
    V v[2] = {acc[r][0] + bias0, acc[r][1] + bias1};
    T row[kCols];
    if (e.accumulate) {
      if (full) {
        v[0] += S::load(out);
        v[1] += S::load(out + S::kLanes);
      } else {
        std::fill(row, row + kCols, T(0));
        std::copy_n(out, cols, row);
        v[0] += S::load(row);
        v[1] += S::load(row + S::kLanes);
      }
    }
    for (V& x : v) {
      if (relu) x = x > T(0) ? x : V{};
      if (leaky) x = x > T(0) ? x : e.slope * x;
    }
    if (full) {
      S::store(out, v[0]);
      S::store(out + S::kLanes, v[1]);
    } else {
      S::store(row, v[0]);
      S::store(row + S::kLanes, v[1]);
      std::copy_n(row, cols, out);
    }
    if (!relu && !leaky) activate_in_place(out, cols, e.activation, e.slope);
  }
}

// One row tile over one panel.
template <typename T, int Rows, ALayout layout>
inline void run_tile(int depth, const T* a, std::ptrdiff_t lda, const T* panel, T* c,
                     std::ptrdiff_t ldc, int cols, const T* bias, const Epilogue<T>& e) {
  typename Simd<T>::Vector acc[Rows][2];
  multiply_tile<T, Rows, layout>(depth, a, lda, panel, acc);
  store_tile<T, Rows>(acc, c, ldc, cols, bias, e);
}

// A tile of `rows` rows (1 <= rows <= kTileRows), dispatched to its instantiation.
template <typename T, ALayout layout, int Rows = Simd<T>::kTileRows>
inline void run_rows(int rows, int depth, const T* a, std::ptrdiff_t lda, const T* panel, T* c,
                     std::ptrdiff_t ldc, int cols, const T* bias, const Epilogue<T>& e) {
  if constexpr (Rows > 1) {
    if (rows < Rows) {
      run_rows<T, layout, Rows - 1>(rows, depth, a, lda, panel, c, ldc, cols, bias, e);
      return;
    }
  }
  run_tile<T, Rows, layout>(depth, a, lda, panel, c, ldc, cols, bias, e);
}

// C (m x n, row stride ldc) op= op(A) op(B) with a depth of `depth`. `a` points at A; with
// kRows op(A) is A (m x depth, row stride lda), with kColumns it is the transpose of A
// (depth x m). `pack` is working memory, kept by the caller across calls.
template <typename T, ALayout layout>
void multiply(int m, int n, int depth, const T* a, std::ptrdiff_t lda, BOperand<T> b, T* c,
              std::ptrdiff_t ldc, const Epilogue<T>& e, MatrixR<T>& pack) {
  constexpr int kCols = Simd<T>::kTileCols;
  constexpr int kRows = Simd<T>::kTileRows;
  // The fewest tiles, with rows spread evenly over them: a tile of a few rows has too few
  // independent accumulators to hide the multiply-add latency (64 rows run as 11+11+11+11+10+10,
  // not 12+12+12+12+12+4).
  const int tiles = (m + kRows - 1) / kRows;
  const T* panels = pack_panels(b, depth, n, pack);
  for (int j = 0; j < n; j += kCols) {
    const T* panel = panels + static_cast<std::ptrdiff_t>(j / kCols) * depth * kCols;
    const int cols = std::min(kCols, n - j);
    const T* bias = e.bias == nullptr ? nullptr : e.bias + j;
    for (int t = 0, i = 0; t < tiles; ++t) {
      const int rows = m / tiles + (t < m % tiles ? 1 : 0);
      const T* a_tile = layout == ALayout::kRows ? a + i * lda : a + i;
      run_rows<T, layout>(rows, depth, a_tile, lda, panel, c + i * ldc + j, ldc, cols, bias, e);
      i += rows;
    }
  }
}

}  // namespace mthrl::nn::detail::gemm
