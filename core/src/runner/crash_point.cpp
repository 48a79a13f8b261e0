#include "crash_point.hpp"

#include <csignal>
#include <cstdlib>

namespace mthrl::runner {

bool crash_requested(std::string_view point) {
  const char* wanted = std::getenv("MTHRL_TEST_CRASH");
  return wanted != nullptr && point == wanted;
}

void crash_now() {
  std::raise(SIGKILL);
  std::abort();  // not reached: SIGKILL cannot be caught
}

}  // namespace mthrl::runner
