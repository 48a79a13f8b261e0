#include "mthrl/trace/trace_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "mthrl/io/read_file.hpp"
#include "mthrl/trace/trace_format.hpp"

namespace mthrl::trace {

namespace {

using io::JsonValue;

constexpr const char* kVehicleFields[] = {"id",    "x",      "y",     "heading",
                                          "speed", "length", "width", "crashed"};

// Where a value sits in the trace, for messages: "episode_0.json: steps[3].vehicles[1]".
std::string at(std::string_view base, std::string_view member) {
  return fmt::format("{}.{}", base, member);
}
std::string at(std::string_view base, std::size_t index) {
  return fmt::format("{}[{}]", base, index);
}

[[noreturn]] void bad(const std::string& where, std::string_view what) {
  throw std::runtime_error(fmt::format("{}: {}", where, what));
}

double number(const JsonValue& object, std::string_view key, const std::string& where) {
  return object.member(key, where).number(at(where, key));
}

int integer(const JsonValue& v, const std::string& where, double low, double high) {
  const double d = v.number(where);
  if (d != std::floor(d) || d < low || d > high) {
    bad(where, fmt::format("expected an integer in [{}, {}], got {}", low, high, d));
  }
  return static_cast<int>(d);
}

bool flag(const JsonValue& object, std::string_view key, const std::string& where) {
  const std::string place = at(where, key);
  return integer(object.member(key, where), place, 0, 1) == 1;
}

std::array<double, 2> point(const JsonValue& v, const std::string& where) {
  const JsonValue::Array& xy = v.items(where);
  if (xy.size() != 2) bad(where, fmt::format("expected [x, y], got {} values", xy.size()));
  return {xy[0].number(at(where, 0)), xy[1].number(at(where, 1))};
}

std::vector<std::array<double, 2>> points(const JsonValue& v, const std::string& where) {
  std::vector<std::array<double, 2>> out;
  const JsonValue::Array& items = v.items(where);
  out.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) out.push_back(point(items[i], at(where, i)));
  return out;
}

TraceVehicle vehicle(const JsonValue& v, const std::string& where) {
  const JsonValue::Array& f = v.items(where);
  if (f.size() != std::size(kVehicleFields)) {
    bad(where, fmt::format("expected {} values, got {}", std::size(kVehicleFields), f.size()));
  }
  auto value = [&](std::size_t i) { return f[i].number(at(where, i)); };
  return {.id = integer(f[0], at(where, 0), 0, std::numeric_limits<int>::max()),
          .x = value(1),
          .y = value(2),
          .heading = value(3),
          .speed = value(4),
          .length = value(5),
          .width = value(6),
          .crashed = integer(f[7], at(where, 7), 0, 1) == 1};
}

TraceStep step(const JsonValue& s, const std::string& where, std::size_t lanes) {
  TraceStep out;
  out.t = number(s, "t", where);
  const std::string vehicles_at = at(where, "vehicles");
  const JsonValue::Array& vehicles = s.member("vehicles", where).items(vehicles_at);
  if (vehicles.empty()) bad(vehicles_at, "no vehicle: the ego comes first");
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    out.vehicles.push_back(vehicle(vehicles[i], at(vehicles_at, i)));
  }
  out.path = points(s.member("path", where), at(where, "path"));
  const double last_lane = static_cast<double>(lanes) - 1;
  out.lane = integer(s.member("lane", where), at(where, "lane"), 0, last_lane);
  out.target_lane = integer(s.member("target_lane", where), at(where, "target_lane"), 0, last_lane);
  out.speed = number(s, "speed", where);
  out.steering = number(s, "steering", where);
  out.acceleration = number(s, "acceleration", where);
  out.reward = number(s, "reward", where);
  out.training_reward = number(s, "training_reward", where);
  out.risk_high = number(s, "K_h", where);
  out.risk_low = number(s, "K_l", where);
  out.high_corrected = flag(s, "high_corrected", where);
  out.low_corrected = flag(s, "low_corrected", where);
  out.safety_stop = flag(s, "safety_stop", where);
  out.collision = flag(s, "collision", where);
  return out;
}

}  // namespace

Trace parse_trace(std::string_view text, std::string_view origin, const io::JsonLimits& limits) {
  const JsonValue root = io::parse_json(text, origin, limits);
  const std::string base(origin);
  Trace t;
  if (root.member("format", base).string(at(base, "format")) != "mthrl-trace") {
    bad(at(base, "format"), "not \"mthrl-trace\"");
  }
  t.version = integer(root.member("version", base), at(base, "version"), 0, 1e9);
  if (t.version != kTraceVersion) {
    bad(at(base, "version"),
        fmt::format("version {}, this build reads version {}", t.version, kTraceVersion));
  }
  const double seed = number(root, "seed", base);
  if (seed < 0 || seed != std::floor(seed)) bad(at(base, "seed"), "not a seed");
  t.seed = static_cast<std::uint64_t>(seed);

  const std::string fields_at = at(base, "vehicle_fields");
  const JsonValue::Array& fields = root.member("vehicle_fields", base).items(fields_at);
  bool fields_ok = fields.size() == std::size(kVehicleFields);
  for (std::size_t i = 0; fields_ok && i < fields.size(); ++i) {
    fields_ok =
        fields[i].kind() == JsonValue::Kind::kString && fields[i].string() == kVehicleFields[i];
  }
  if (!fields_ok) bad(fields_at, "not the fields id, x, y, heading, speed, length, width, crashed");

  const std::string road_at = at(base, "road");
  const std::string lanes_at = at(road_at, "lanes");
  const JsonValue& road = root.member("road", base);
  const JsonValue::Array& lanes = road.member("lanes", road_at).items(lanes_at);
  if (lanes.empty()) bad(lanes_at, "no lane");
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const std::string lane_at = at(lanes_at, i);
    t.lanes.push_back(
        {.width = number(lanes[i], "width", lane_at),
         .centre = points(lanes[i].member("centre", lane_at), at(lane_at, "centre"))});
  }

  const std::string steps_at = at(base, "steps");
  const JsonValue::Array& steps = root.member("steps", base).items(steps_at);
  t.steps.reserve(steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    t.steps.push_back(step(steps[i], at(steps_at, i), t.lanes.size()));
  }

  const std::string metrics_at = at(base, "metrics");
  for (const auto& [name, value] : root.member("metrics", base).members(metrics_at)) {
    t.metrics.emplace_back(name, value.number(at(metrics_at, name)));
  }
  return t;
}

std::string read_trace_text(const std::filesystem::path& path, const io::JsonLimits& limits) {
  std::string text = io::read_file_bounded(path, limits.max_bytes);
  parse_trace(text, path.string(), limits);
  return text;
}

Trace read_trace(const std::filesystem::path& path, const io::JsonLimits& limits) {
  return parse_trace(io::read_file_bounded(path, limits.max_bytes), path.string(), limits);
}

}  // namespace mthrl::trace
