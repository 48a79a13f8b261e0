#include "mthrl/nn/lr_schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "option_checks.hpp"

namespace mthrl::nn {

double LrSchedule::at(std::int64_t step) const {
  if (decay_steps <= 0) return initial;
  const double progress =
      static_cast<double>(std::min(step, decay_steps)) / static_cast<double>(decay_steps);
  return initial + (final - initial) * progress;
}

bool LrSchedule::is_valid(std::string* error) const {
  std::string message;
  if (!(std::isfinite(initial) && initial > 0)) {
    message = fmt::format("learning rate must be finite and > 0, got {}", initial);
  } else if (!(std::isfinite(final) && final >= 0)) {
    message = fmt::format("final learning rate must be finite and >= 0, got {}", final);
  } else if (decay_steps < 0) {
    message = fmt::format("decay_steps must be >= 0, got {}", decay_steps);
  }
  return detail::no_problem(message, error);
}

}  // namespace mthrl::nn
