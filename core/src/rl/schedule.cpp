#include "mthrl/rl/schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mthrl::rl {

double Schedule::at(std::int64_t step) const {
  if (kind == ScheduleKind::kConstant) return initial;
  if (step >= decay_steps) return final;  // exactly final, whatever the rounding below
  const double f = static_cast<double>(std::max<std::int64_t>(step, 0)) / decay_steps;
  if (kind == ScheduleKind::kLinear) return initial + (final - initial) * f;
  return initial * std::pow(final / initial, f);
}

bool Schedule::is_valid(std::string* error) const {
  std::string why;
  if (!std::isfinite(initial) || !std::isfinite(final)) {
    why = fmt::format("initial and final must be finite, got {} and {}", initial, final);
  } else if (decay_steps < 0) {
    why = fmt::format("decay_steps must be >= 0, got {}", decay_steps);
  } else if (kind == ScheduleKind::kExponential && (initial <= 0 || final <= 0)) {
    why = fmt::format("an exponential schedule needs initial and final > 0, got {} and {}", initial,
                      final);
  }
  if (error != nullptr) *error = why;
  return why.empty();
}

std::string_view to_string(ScheduleKind kind) {
  switch (kind) {
    case ScheduleKind::kConstant:
      return "constant";
    case ScheduleKind::kLinear:
      return "linear";
    case ScheduleKind::kExponential:
      return "exponential";
  }
  return "?";
}

KeyTable<Schedule> schedule_keys(const std::string& what, double lo, double hi) {
  std::vector<std::pair<std::string, ScheduleKind>> kinds;
  for (ScheduleKind k :
       {ScheduleKind::kConstant, ScheduleKind::kLinear, ScheduleKind::kExponential}) {
    kinds.emplace_back(to_string(k), k);
  }
  KeyTable<Schedule> table = {
      KeySpec::choice("schedule", &Schedule::kind, kinds)
          .doc("how the " + what + " changes with the step count"),
      KeySpec::real("initial", &Schedule::initial).in_range(lo, hi).doc(what + " at step 0"),
      KeySpec::real("final", &Schedule::final)
          .in_range(lo, hi)
          .doc(what + " after decay_steps (unused when constant)"),
      KeySpec::integer("decay_steps", &Schedule::decay_steps)
          .at_least(0)
          .doc("steps from initial to final"),
  };
  table.check("initial", [](const Schedule& s) {
    std::string error;
    s.is_valid(&error);
    return error;
  });
  return table;
}

}  // namespace mthrl::rl
