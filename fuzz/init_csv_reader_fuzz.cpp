// libFuzzer target for the highway env's init-CSV reader (plugins/envs/highway/init_csv.hpp),
// which places highway-env's vehicles for the parity replays. An input is the file's text
// (fuzz/corpus/init_csv_reader/ holds examples). The reader must either return vehicles or throw
// std::runtime_error; any other exception, crash or sanitizer report is a bug.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "init_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const highway::Road road(3, 4.0, 10000.0, 30.0);
  try {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::vector<highway::Vehicle> vehicles = highway::parse_init_csv(text, "init.csv", road);
    // What the reader accepted keeps the invariants the simulator relies on.
    if (vehicles.empty()) __builtin_trap();
    for (const highway::Vehicle& v : vehicles) {
      if (v.lane < 0 || v.lane >= road.lane_count() || !std::isfinite(v.x) ||
          !std::isfinite(v.speed) || !std::isfinite(v.cos_heading)) {
        __builtin_trap();
      }
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
