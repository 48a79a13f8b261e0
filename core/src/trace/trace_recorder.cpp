#include "mthrl/trace/trace_recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string_view>

#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/io/atomic_file.hpp"

namespace mthrl::trace {

namespace {

constexpr double kLaneSampling = 10.0;  // [m] between centreline points
constexpr double kRoadMargin = 100.0;   // [m] of road drawn beyond the vehicles

// A number with `decimals` decimals and no trailing zeros ("12.5", "-0.003", "4"): compact, and
// JSON (never NaN or infinite: those become null).
void number(std::string& out, double value, int decimals = 3) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  const std::size_t start = out.size();
  fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
  if (out.find('.', start) == std::string::npos) return;
  while (out.back() == '0') out.pop_back();
  if (out.back() == '.') out.pop_back();
  if (out.compare(start, std::string::npos, "-0") == 0) out.replace(start, 2, "0");
}

void flag(std::string& out, bool value) { out += value ? '1' : '0'; }

// ,"name":value of a step object.
void member(std::string& out, std::string_view name, double value, int decimals = 3) {
  fmt::format_to(std::back_inserter(out), ",\"{}\":", name);
  number(out, value, decimals);
}
void member(std::string& out, std::string_view name, bool value) {
  fmt::format_to(std::back_inserter(out), ",\"{}\":", name);
  flag(out, value);
}

// [x,y], after a comma unless it is the first of its array.
void point(std::string& out, bool first, double x, double y) {
  out += first ? "[" : ",[";
  number(out, x);
  out += ',';
  number(out, y);
  out += ']';
}

}  // namespace

void TraceRecorder::begin(const DrivingScene& scene, std::uint64_t seed) {
  started_ = true;
  seed_ = seed;
  steps_text_.clear();
  steps_ = 0;
  x_min_ = x_max_ = scene.ego().x;
}

void TraceRecorder::add_step(const DrivingScene& scene, const MotionGuidance* guidance,
                             const metrics::StepSample& sample) {
  if (!started_) throw std::logic_error("trace: add_step() before begin()");
  std::string& out = steps_text_;
  if (steps_ > 0) out += ',';
  out += "{\"t\":";
  number(out, sample.time_s);
  out += ",\"vehicles\":[";
  bool first = true;
  for (const VehicleState& v : scene.vehicles()) {
    x_min_ = std::min(x_min_, v.x);
    x_max_ = std::max(x_max_, v.x);
    out += first ? "[" : ",[";
    first = false;
    fmt::format_to(std::back_inserter(out), "{},", v.id);
    for (double value : {v.x, v.y, v.heading, v.speed, v.length, v.width}) {
      number(out, value);
      out += ',';
    }
    flag(out, v.crashed);
    out += ']';
  }
  out += "],\"path\":[";
  if (guidance != nullptr) {
    for (std::size_t j = 0; j < guidance->points.size(); ++j) {
      double x = 0, y = 0;
      guidance::frame_to_world(scene, guidance->frame, guidance->points[j], &x, &y);
      point(out, j == 0, x, y);
    }
  }
  const metrics::SafetyRecord& k = sample.safety;
  out += "],\"lane\":" + std::to_string(sample.lane);
  out += ",\"target_lane\":" + std::to_string(sample.target_lane);
  member(out, "speed", sample.speed);
  member(out, "steering", sample.steering, 4);
  member(out, "acceleration", sample.acceleration);
  member(out, "reward", sample.scoring_reward, 4);
  member(out, "training_reward", sample.training_reward, 4);
  member(out, "K_h", k.risk_high, 4);
  member(out, "K_l", k.risk_low, 4);
  member(out, "high_corrected", k.high_corrected);
  member(out, "low_corrected", k.low_corrected);
  member(out, "safety_stop", k.stop);
  member(out, "collision", sample.collision);
  out += '}';
  ++steps_;
}

std::string TraceRecorder::json(const DrivingScene& scene,
                                const metrics::EpisodeSummary& summary) const {
  if (!started_) throw std::logic_error("trace: json() before begin()");
  std::string out =
      fmt::format("{{\"format\":\"mthrl-trace\",\"version\":{},\"seed\":{}", kTraceVersion, seed_);
  out +=
      ",\"vehicle_fields\":[\"id\",\"x\",\"y\",\"heading\",\"speed\",\"length\",\"width\","
      "\"crashed\"],\"road\":{\"lanes\":[";
  const double from = x_min_ - kRoadMargin, to = x_max_ + kRoadMargin;
  for (int lane = 0; lane < scene.lane_count(); ++lane) {
    out += lane == 0 ? "{\"width\":" : ",{\"width\":";
    number(out, scene.lane_width(lane));
    out += ",\"centre\":[";
    const double s_from = scene.to_frenet(lane, from, 0).s, s_to = scene.to_frenet(lane, to, 0).s;
    const int n = std::max(2, static_cast<int>(std::ceil((s_to - s_from) / kLaneSampling)) + 1);
    for (int i = 0; i < n; ++i) {
      double x = 0, y = 0;
      scene.from_frenet(lane, {s_from + (s_to - s_from) * i / (n - 1), 0.0}, &x, &y);
      point(out, i == 0, x, y);
    }
    out += "]}";
  }
  out += "]},\"steps\":[" + steps_text_ + "],\"metrics\":{";
  for (std::size_t i = 0; i < metrics::kEpisodeColumns.size(); ++i) {
    const metrics::Metric m = metrics::kEpisodeColumns[i];
    out += fmt::format("{}\"{}\":", i == 0 ? "" : ",", metrics::csv_name(m));
    number(out, summary.value(m), 6);
  }
  out += "}}\n";
  return out;
}

void TraceRecorder::write(const std::filesystem::path& path, const DrivingScene& scene,
                          const metrics::EpisodeSummary& summary) const {
  write_file_atomically(path, json(scene, summary));
}

}  // namespace mthrl::trace
