#pragma once
// Learning-rate schedules, evaluated at an optimiser's update count.
//
//   nn::LrSchedule::constant(3e-4)
//   nn::LrSchedule::linear(1e-4, 0.25e-4, 100'000)   // 1e-4 -> 2.5e-5 over 100k updates, then flat

#include <cstdint>
#include <string>

#include "mthrl/export.hpp"

namespace mthrl::nn {

struct LrSchedule {
  static LrSchedule constant(double rate) { return {rate, rate, 0}; }
  static LrSchedule linear(double initial, double final, std::int64_t decay_steps) {
    return {initial, final, decay_steps};
  }

  // The rate of update number `step` (0 for the first): initial, moving linearly to final over
  // decay_steps updates and staying there.
  MTHRL_API double at(std::int64_t step) const;
  // Rates finite and > 0 (final may be 0), decay_steps >= 0; else false with *error set.
  MTHRL_API bool is_valid(std::string* error) const;

  double initial = 1e-3;
  double final = 1e-3;
  std::int64_t decay_steps = 0;  // 0: constant
};

}  // namespace mthrl::nn
