#pragma once
// Bounds: the box low[i] <= x[i] <= high[i] of a vector of continuous values. One type serves
// every place the SDK speaks of a box: an env's action (EnvSpec::action), a policy's continuous
// action (PolicySetup::continuous) and the parameters of each high-level option
// (PolicySetup::option_params, HighActionSpace::Option::params).
//
// Normalised values. Policies work in [-1, 1]; a runner maps their values onto bounds that may
// change from state to state (the hybrid action space of Eq. 17) with from_unit(), and back with
// to_unit():
//
//   x = low + (u + 1) / 2 (high - low),   u in [-1, 1]
//
// A parameter whose bounds are equal is fixed there: every u maps to low, and low maps to u = 0.

#include <cstddef>
#include <span>
#include <vector>

#include "mthrl/export.hpp"

namespace mthrl {

struct MTHRL_API Bounds {
  std::vector<double> low;
  std::vector<double> high;

  std::size_t size() const { return low.size(); }

  // Throws std::invalid_argument, naming `what` and the index, unless low and high have the same
  // size and every bound is finite with low[i] <= high[i].
  void check(const char* what) const;

  // The value of normalised u (clamped to [-1, 1]) for component i.
  double from_unit(std::size_t i, double u) const;
  // The normalised value of x for component i, clamped to [-1, 1]; 0 for a fixed component.
  double to_unit(std::size_t i, double x) const;

  // Component-wise forms; `unit`, `physical` and this box have the same size (else
  // std::invalid_argument).
  void from_unit(std::span<const double> unit, std::span<double> physical) const;
  void to_unit(std::span<const double> physical, std::span<double> unit) const;
};

}  // namespace mthrl
