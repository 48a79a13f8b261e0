#pragma once
// Schedules of a scalar by step count: exploration epsilon, noise sigma, ...
//
//   auto eps = rl::Schedule::linear(0.5, 0.01, 10'000);   // 0.5 -> 0.01 over 10k steps, then flat
//   double e = eps.at(step);
//
// Kinds (t = step, T = decay_steps, v0 = initial, v1 = final):
//   constant      v0
//   linear        v0 + (v1 - v0) min(t, T) / T
//   exponential   v0 (v1 / v0)^(min(t, T) / T)      geometric: equal ratios per step; v0, v1 > 0
// With T = 0 a decaying schedule is v1 from the start.
//
// Config: schedule_keys(), included under a prefix such as "epsilon": <prefix>.schedule
// (constant|linear|exponential), <prefix>.initial, <prefix>.final, <prefix>.decay_steps.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"

namespace mthrl::rl {

enum class ScheduleKind { kConstant, kLinear, kExponential };

struct MTHRL_API Schedule {
  static Schedule constant(double value) { return {ScheduleKind::kConstant, value, value, 0}; }
  static Schedule linear(double initial, double final, std::int64_t decay_steps) {
    return {ScheduleKind::kLinear, initial, final, decay_steps};
  }
  static Schedule exponential(double initial, double final, std::int64_t decay_steps) {
    return {ScheduleKind::kExponential, initial, final, decay_steps};
  }

  double at(std::int64_t step) const;
  // Finite values, decay_steps >= 0, both > 0 for exponential; else false with *error set.
  bool is_valid(std::string* error) const;

  ScheduleKind kind = ScheduleKind::kConstant;
  double initial = 0;
  double final = 0;
  std::int64_t decay_steps = 0;
};

// "constant", "linear", "exponential".
MTHRL_API std::string_view to_string(ScheduleKind kind);

// The four keys of a schedule; `what` documents the scheduled value ("epsilon of
// epsilon-greedy"), `lo`/`hi` bound initial and final. Reading fails at "initial" when
// is_valid does.
MTHRL_API KeyTable<Schedule> schedule_keys(const std::string& what, double lo, double hi);

}  // namespace mthrl::rl
