#include "mthrl/rl/schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mthrl/config/error.hpp"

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

std::vector<KeySpec> schedule_keys(const std::string& prefix, const Schedule& d,
                                   const std::string& what, double lo, double hi) {
  return {
      KeySpec::choice(prefix + ".schedule", std::string(to_string(d.kind)),
                      {"constant", "linear", "exponential"})
          .doc("how the " + what + " changes with the step count"),
      KeySpec::real(prefix + ".initial", d.initial).in_range(lo, hi).doc(what + " at step 0"),
      KeySpec::real(prefix + ".final", d.final)
          .in_range(lo, hi)
          .doc(what + " after decay_steps (unused when constant)"),
      KeySpec::integer(prefix + ".decay_steps", d.decay_steps)
          .at_least(0)
          .doc("steps from initial to final"),
  };
}

Schedule read_schedule(const Settings& s, const std::string& prefix) {
  Schedule out;
  const std::string& kind = s.string(prefix + ".schedule");
  out.kind = kind == "linear"        ? ScheduleKind::kLinear
             : kind == "exponential" ? ScheduleKind::kExponential
                                     : ScheduleKind::kConstant;
  out.initial = s.real(prefix + ".initial");
  out.final = s.real(prefix + ".final");
  out.decay_steps = s.integer(prefix + ".decay_steps");
  std::string error;
  if (!out.is_valid(&error)) {
    const std::string key = prefix + ".initial";
    throw ConfigError(s.where(key), s.path(key), error);
  }
  return out;
}

}  // namespace mthrl::rl
