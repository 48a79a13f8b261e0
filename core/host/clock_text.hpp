#pragma once
// "h:mm:ss" of a duration, for the progress lines of `mthrl train` and `mthrl sweep`.

#include <fmt/format.h>

#include <string>

namespace mthrl::host {

inline std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace mthrl::host
