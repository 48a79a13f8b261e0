#pragma once
// Validation shared by the optimiser options (Ceres style: the first problem, in one sentence).

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "mthrl/nn/lr_schedule.hpp"

namespace mthrl::nn::detail {

// The first problem of the schedule or the decay, or "" when both are fine.
inline std::string lr_and_decay_problem(const LrSchedule& lr, double weight_decay) {
  std::string message;
  if (!lr.is_valid(&message)) return "lr: " + message;
  if (!(std::isfinite(weight_decay) && weight_decay >= 0)) {
    return fmt::format("weight_decay must be finite and >= 0, got {}", weight_decay);
  }
  return "";
}

// is_valid's tail: true for no problem, else false with *error (if given) set.
inline bool no_problem(const std::string& problem, std::string* error) {
  if (problem.empty()) return true;
  if (error != nullptr) *error = problem;
  return false;
}

// The options if valid; else throws std::invalid_argument("<what>: <problem>").
template <typename Options>
const Options& validated(const Options& options, const char* what) {
  std::string error;
  if (!options.is_valid(&error)) throw std::invalid_argument(fmt::format("{}: {}", what, error));
  return options;
}

}  // namespace mthrl::nn::detail
