#pragma once
// A cache-friendly transpose, for products that would otherwise read a row-major operand down
// its columns. Eigen's own `t = a.transpose()` walks the destination with a stride and is
// several times slower; this one swaps square tiles of one SIMD packet per row in registers.

#include <Eigen/Core>

#include "mthrl/nn/matrix.hpp"

namespace mthrl::nn::detail {

// out = a^T.
template <typename T>
void transpose_into(ConstMatrixMap<T> a, MatrixR<T>& out) {
  out.resize(a.cols(), a.rows());
  const Eigen::Index rows = a.rows();
  const Eigen::Index cols = a.cols();
  const T* in = a.data();
  T* t = out.data();
  Eigen::Index i = 0;
// Eigen's packet types are SIMD vector types whose alignment attributes GCC warns it drops when
// they are template arguments; Eigen silences the same warning for its own code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"
  using Packet = typename Eigen::internal::packet_traits<T>::type;
  constexpr int kTile = Eigen::internal::unpacket_traits<Packet>::size;
  if constexpr (kTile > 1) {
    for (; i + kTile <= rows; i += kTile) {
      Eigen::Index j = 0;
      for (; j + kTile <= cols; j += kTile) {
        Eigen::internal::PacketBlock<Packet, kTile> tile;
        for (int r = 0; r < kTile; ++r) {
          tile.packet[r] = Eigen::internal::ploadu<Packet>(in + (i + r) * cols + j);
        }
        Eigen::internal::ptranspose(tile);
        for (int r = 0; r < kTile; ++r) {
          Eigen::internal::pstoreu(t + (j + r) * rows + i, tile.packet[r]);
        }
      }
      for (; j < cols; ++j) {
        for (Eigen::Index r = i; r < i + kTile; ++r) t[j * rows + r] = in[r * cols + j];
      }
    }
  }
#pragma GCC diagnostic pop
  for (; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) t[j * rows + i] = in[i * cols + j];
  }
}

}  // namespace mthrl::nn::detail
