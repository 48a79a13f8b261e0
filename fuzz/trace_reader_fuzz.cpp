// libFuzzer target for the trace reader (mthrl/trace/trace_reader.hpp) and the bounded JSON
// reader under it (mthrl/io/json.hpp). An input is the text of a trace (fuzz/corpus/trace_reader/
// holds small real ones). The reader must return a trace or throw std::runtime_error, within its
// limits; any other exception, crash, hang or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "mthrl/trace/trace_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const mthrl::trace::Trace t = mthrl::trace::parse_trace(
        text, "fuzz.json", {.max_bytes = 1 << 20, .max_depth = 16, .max_values = 1 << 16});
    // A trace that passed the checks keeps what its users index by.
    for (const mthrl::trace::TraceStep& s : t.steps) {
      if (s.vehicles.empty() || s.lane < 0 || s.lane >= static_cast<int>(t.lanes.size())) {
        __builtin_trap();
      }
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
