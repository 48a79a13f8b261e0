#pragma once
// Exploration noise and clipping on plain vectors.
//
//   rl::add_gaussian(params, sigma, rng);               // x_i += sigma N(0, 1)
//   rl::clip(params, low, high);                        // low_i <= x_i <= high_i
//   double e = rl::clipped_normal(rng, 0.2, 0.5);       // TD3 target smoothing: clip(N(0, .2),
//   +-.5)

#include <span>

#include "mthrl/export.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::rl {

// Adds independent N(0, sigma^2) noise to every value (sigma >= 0; 0 draws nothing).
MTHRL_API void add_gaussian(std::span<double> values, double sigma, Rng& rng);
MTHRL_API void add_gaussian(std::span<float> values, double sigma, Rng& rng);

// Clamps values[i] to [low[i], high[i]]; the three spans have one size.
MTHRL_API void clip(std::span<double> values, std::span<const double> low,
                    std::span<const double> high);
// Clamps every value to [low, high].
MTHRL_API void clip(std::span<double> values, double low, double high);

// sigma N(0, 1) clamped to [-limit, limit].
MTHRL_API double clipped_normal(Rng& rng, double sigma, double limit);

}  // namespace mthrl::rl
