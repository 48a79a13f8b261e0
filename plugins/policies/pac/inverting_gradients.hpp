#pragma once
// Inverting gradients (Hausknecht & Stone 2016) for bounded parameters without a squashing
// output: with the ascent direction g = dQ/dp,
//   g > 0:  g *= (p_max - p) / (p_max - p_min)
//   g <= 0: g *= (p - p_min) / (p_max - p_min)
// so updates slow down towards a bound and reverse beyond it.

#include "mthrl/nn/matrix.hpp"

namespace mthrl::pac {

// Applies the rule elementwise to `ascent` (same shape as `p`) in place.
void invert_gradients(nn::Matrix& ascent, nn::ConstMatrixRef<float> p, float p_min, float p_max);

}  // namespace mthrl::pac
