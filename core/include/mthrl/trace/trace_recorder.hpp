#pragma once
// TraceRecorder: test episodes as compact JSON traces, what `mthrl eval --record N` writes to
// traces/episode_<k>.json (docs/traces.md gives the format). A trace holds the road, and per step
// every vehicle's pose and size, the ego's guidance path, the safety module's risk and
// interventions, the executed action and the rewards; then the episode's metrics.
//
//   trace::TraceRecorder recorder;
//   runner.set_step_sink([&](const metrics::StepSample& s) {
//     if (s.step == 0) recorder.begin(env.scene(), seed);
//     recorder.add_step(env.scene(), runner.guidance(), s);
//   });
//   ... run the episode ...
//   recorder.write(dir / "episode_0.json", env.scene(), result.metrics);   // atomically
//
// Sizes: about 60 bytes per vehicle and step (positions in mm), so a 100 s episode of the
// paper's scenario (1,000 steps, 21 vehicles) is about 1.5 MB.

#include <cstdint>
#include <filesystem>
#include <string>

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/metrics/episode_metrics.hpp"
#include "mthrl/metrics/episode_summary.hpp"
#include "mthrl/scene.hpp"
#include "mthrl/trace/trace_format.hpp"

namespace mthrl::trace {

class MTHRL_API TraceRecorder {
 public:
  // Starts a trace of the episode whose env seed is `seed`, on the scene after its first step or
  // reset; forgets any earlier one.
  void begin(const DrivingScene& scene, std::uint64_t seed);
  // One step: the scene after it, the guidance being driven (null for a method without one) and
  // the step's metrics sample (actions, reward, safety record). Throws std::logic_error before
  // begin().
  void add_step(const DrivingScene& scene, const MotionGuidance* guidance,
                const metrics::StepSample& sample);
  std::int64_t steps() const { return steps_; }

  // The whole trace with the episode's metrics: one JSON object (docs/traces.md). `scene` gives
  // the road's geometry (any state of the episode's env: the road does not change), its lanes'
  // centrelines sampled every 10 m over where the vehicles went.
  std::string json(const DrivingScene& scene, const metrics::EpisodeSummary& summary) const;
  // json() written atomically; throws std::runtime_error naming the path.
  void write(const std::filesystem::path& path, const DrivingScene& scene,
             const metrics::EpisodeSummary& summary) const;

 private:
  bool started_ = false;
  std::uint64_t seed_ = 0;
  std::string steps_text_;  // the step objects, comma-separated
  std::int64_t steps_ = 0;
  double x_min_ = 0, x_max_ = 0;  // where the vehicles went, for the lane polylines
};

}  // namespace mthrl::trace
