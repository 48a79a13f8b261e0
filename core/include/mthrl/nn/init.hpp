#pragma once
// Weight initialisers. Weights are fan_in x fan_out (a layer computes x w with x Bxfan_in); every
// initialiser draws from the rl::Rng it is given (mthrl/rl/rng.hpp), never from a global one, so
// it draws the same numbers on every platform.
//
//   orthogonal(gain)      gain * Q, Q with orthonormal rows or columns (whichever are fewer),
//                         from the QR decomposition of a Gaussian matrix (Saxe et al. 2014);
//                         gain sqrt(2) for ReLU hidden layers, 1 or 0.01 for outputs.
//   xavier_uniform(gain)  U(-a, a), a = gain * sqrt(6 / (fan_in + fan_out)) (Glorot & Bengio).
//   he_normal(gain)       N(0, s^2), s = gain * sqrt(2 / fan_in) (He et al.); gain 1 is He's.
//   zeros                 all zero (gain unused).

#include <optional>
#include <string_view>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::nn {

enum class InitKind { kOrthogonal, kXavierUniform, kHeNormal, kZeros };

struct Init {
  InitKind kind = InitKind::kOrthogonal;
  double gain = 1.0;
};

// Fills `weight` (its shape is kept) as `init` says.
template <typename T>
MTHRL_API void initialize(MatrixR<T>& weight, const Init& init, rl::Rng& rng);

// Config names: "orthogonal", "xavier_uniform", "he_normal", "zeros".
MTHRL_API std::string_view to_string(InitKind kind);
MTHRL_API std::optional<InitKind> parse_init(std::string_view name);

}  // namespace mthrl::nn
