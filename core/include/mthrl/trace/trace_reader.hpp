#pragma once
// Reading an episode trace back (docs/traces.md): what `mthrl view` and scripts use. Every input,
// whatever its content, is read in bounded time and memory (io::JsonLimits) or refused with one
// line naming the file, the place in the trace and the reason.
//
//   const trace::Trace t = trace::read_trace("test/traces/episode_0.json");
//   for (const trace::TraceStep& s : t.steps) ... s.vehicles[0].x ...

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/io/json.hpp"

namespace mthrl::trace {

struct TraceLane {
  double width = 0;
  std::vector<std::array<double, 2>> centre;  // [x, y] world points
};

struct TraceVehicle {
  int id = 0;
  double x = 0, y = 0, heading = 0, speed = 0, length = 0, width = 0;
  bool crashed = false;
};

struct TraceStep {
  double t = 0;
  std::vector<TraceVehicle> vehicles;       // the ego first
  std::vector<std::array<double, 2>> path;  // the guidance's points in world coordinates
  int lane = 0, target_lane = 0;
  double speed = 0, steering = 0, acceleration = 0, risk_high = 0, risk_low = 0;
  double reward = 0, training_reward = 0;  // scoring, and with the K terms (Eq. 20)
  bool high_corrected = false, low_corrected = false, safety_stop = false, collision = false;
};

struct Trace {
  int version = 0;
  std::uint64_t seed = 0;
  std::vector<TraceLane> lanes;
  std::vector<TraceStep> steps;
  std::vector<std::pair<std::string, double>> metrics;  // the episodes.csv row, in its order
};

// Parses and checks a trace; `origin` names it in errors. Throws std::runtime_error
// "<origin>: <where in the trace>: <reason>" for anything that is not a version-1 trace, and
// for text beyond `limits` (the JSON limits: size, depth, number of values).
MTHRL_API Trace parse_trace(std::string_view text, std::string_view origin,
                            const io::JsonLimits& limits = {});
// The file at `path`: refused before reading when it is larger than limits.max_bytes.
MTHRL_API Trace read_trace(const std::filesystem::path& path, const io::JsonLimits& limits = {});
// The file's text, checked as read_trace() checks it (for a viewer that embeds it).
MTHRL_API std::string read_trace_text(const std::filesystem::path& path,
                                      const io::JsonLimits& limits = {});

}  // namespace mthrl::trace
