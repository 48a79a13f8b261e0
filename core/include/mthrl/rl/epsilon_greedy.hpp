#pragma once
// Epsilon-greedy choice over discrete options.

#include <span>

#include "mthrl/export.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::rl {

// The first index of the largest value (ties: the lowest index). values must not be empty.
MTHRL_API int argmax(std::span<const double> values);

// With probability epsilon a uniformly random index of values, else argmax(values). Always draws
// one uniform and, when exploring, one uniform_int, so the stream advances by a known amount.
MTHRL_API int epsilon_greedy(std::span<const double> values, double epsilon, Rng& rng);

}  // namespace mthrl::rl
