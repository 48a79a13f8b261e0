#pragma once
// Target networks: soft (Polyak) and hard updates of one parameter list from another.
//
//   nn::polyak_update(critic_target.parameters(), critic.parameters(), 0.005f);
//
// Both lists must have the same length and matching shapes, position by position
// (std::invalid_argument naming the first mismatch otherwise). No allocation.

#include "mthrl/export.hpp"
#include "mthrl/nn/parameter.hpp"

namespace mthrl::nn {

// target = (1 - tau) target + tau source, tau in [0, 1].
template <typename T>
MTHRL_API void polyak_update(const ParameterList<T>& target, const ParameterList<T>& source, T tau);

// target = source.
template <typename T>
MTHRL_API void hard_update(const ParameterList<T>& target, const ParameterList<T>& source);

}  // namespace mthrl::nn
