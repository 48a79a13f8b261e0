#pragma once
// The register-blocked micro-kernel of the layer products (gemm.hpp): one tile of `Rows` rows and
// two SIMD vectors of columns of C = op(A) B, over the whole depth, with B packed into a
// contiguous panel. Written with GCC/Clang vector extensions, one code path for every target:
// the vector width follows what the compiler may use (64 bytes with AVX-512, 32 with AVX, else
// 16), and `acc += a * b` contracts to fused multiply-adds where the target has them.

#include <cstddef>
#include <cstring>

namespace mthrl::nn::detail::gemm {

#if defined(__AVX512F__)
inline constexpr int kVectorBytes = 64;
inline constexpr int kVectorRegisters = 32;
#elif defined(__AVX__)
inline constexpr int kVectorBytes = 32;
inline constexpr int kVectorRegisters = 16;
#elif defined(__aarch64__)
inline constexpr int kVectorBytes = 16;
inline constexpr int kVectorRegisters = 32;
#else
inline constexpr int kVectorBytes = 16;
inline constexpr int kVectorRegisters = 16;
#endif

template <typename T>
struct Simd {
  typedef T Vector __attribute__((vector_size(kVectorBytes)));
  static constexpr int kLanes = kVectorBytes / sizeof(T);
  // A tile is two vectors wide: with one, each broadcast of an A value would feed only one
  // multiply-add and the loads would limit the kernel.
  static constexpr int kTileCols = 2 * kLanes;
  // Two accumulators per row, plus the two B vectors and one broadcast A value, must fit the
  // vector registers. With 32 registers 14 rows would fit, but then the row offsets of A no
  // longer fit the general registers and the loop reloads them: 12 rows measured 1-4% faster.
  static constexpr int kTileRows = kVectorRegisters == 32 ? 12 : (kVectorRegisters - 3) / 2;

  // Unaligned loads and stores without aliasing questions; they compile to single moves.
  static Vector load(const T* p) {
    Vector v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static void store(T* p, Vector v) { std::memcpy(p, &v, sizeof v); }
};

// How the tile's rows of op(A) are laid out: kRows reads A (M x K, row-major) along its rows,
// kColumns reads the columns of A (K x M, row-major), i.e. op(A) = A^T, for which the values of
// one depth step are contiguous.
enum class ALayout { kRows, kColumns };

// acc = op(A)[0..Rows) * panel over `depth` steps; `a` points at op(A)(0, 0), `lda` is A's row
// stride and `panel` holds depth rows of kTileCols contiguous values.
template <typename T, int Rows, ALayout layout>
inline void multiply_tile(int depth, const T* a, std::ptrdiff_t lda, const T* panel,
                          typename Simd<T>::Vector (&acc)[Rows][2]) {
  using S = Simd<T>;
  for (int r = 0; r < Rows; ++r) acc[r][0] = acc[r][1] = typename S::Vector{};
  for (int k = 0; k < depth; ++k) {
    const auto b0 = S::load(panel);
    const auto b1 = S::load(panel + S::kLanes);
    panel += S::kTileCols;
    for (int r = 0; r < Rows; ++r) {
      const T x = layout == ALayout::kRows ? a[r * lda + k] : a[r];
      acc[r][0] += x * b0;
      acc[r][1] += x * b1;
    }
    if (layout == ALayout::kColumns) a += lda;
  }
}

}  // namespace mthrl::nn::detail::gemm
