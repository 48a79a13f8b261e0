#pragma once
// EpisodeMetrics: accumulates the Table II metrics of one episode from the DrivingScene after each
// low-level step and the action that was executed in it. The runner and `mthrl eval` own one and
// reuse it for every episode:
//
//   metrics::EpisodeMetrics m;                       // or m({.keep_samples = true})
//   m.begin(env.scene());                            // after reset
//   for (each low-level step) {
//     env.step(action);                              // the action after any safety correction
//     m.record_step(env.scene(), {.steering = a[0], .acceleration = a[1],
//                                 .scoring_reward = r, .training_reward = r_train,
//                                 .period = 0.1, .target_lane = guidance_lane});
//   }
//   const metrics::EpisodeSummary s = m.finish();    // TR, DS, ..., TTC_T, TR_train, steps, time_s
//
// Each step's values are sampled on the scene after the step; every per-step mean runs over the
// steps of the episode (the state at reset is not a sample). Definitions (docs/metrics.md):
//   TR       = sum over steps of period x scoring_reward;  TR_train the same with training_reward;
//   DS       = mean ego().speed;
//   AS, AA   = mean |steering|, mean |acceleration| of the executed action;
//   CDD      = mean |ego_centre_offset()|;
//   CR_step  = collisions / steps, a collision being a step whose violation().collision is true
//              while it was false after the previous step (or at begin), so that an ego that
//              stays crashed counts once;  CR_episode = 1 if any collision, else 0;
//   TTC_C    = mean ttc_to_leader(ego().lane, ttc_cap);
//   TTC_T    = mean ttc_to_leader(target_lane, ttc_cap), target_lane defaulting to ego().lane;
//   TLC      = lane changes, counted when the ego has settled in a new lane (below);
//   K_l, high_corrected, low_corrected = means of SafetyRecord's risk_low and flags;
//   safety_stops = steps whose SafetyRecord::stop is set.
//
// Lane changes: the accumulator keeps a reference lane, the ego's lane at begin(). After a step,
// when the ego's lane differs from the reference lane and the ego is within
// settle_fraction x lane_width of that lane's centreline, TLC grows by the number of lanes moved
// and the new lane becomes the reference. A lane index that flickers while the ego straddles a
// lane line therefore counts nothing until the ego settles, and a manoeuvre aborted back into the
// reference lane counts nothing. At finish(), an ego that has left the reference lane without
// settling yet (an episode that ends mid-manoeuvre) counts that change too.
//
// Steady state: record_step() allocates nothing unless keep_samples is set (then the sample buffer
// grows only while an episode is longer than every earlier one); the step sink, when set, is
// called with each StepSample and may copy what it wants.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/metrics/episode_summary.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::rl {
class StateVisitor;
}  // namespace mthrl::rl

namespace mthrl::metrics {

// What the safety module did at one step (all zero without a `safety:` section).
struct SafetyRecord {
  double risk_high = 0;         // K^h of the guidance being driven (Eq. 21)
  double risk_low = 0;          // K^l after the step
  bool high_corrected = false;  // the guidance is the high correction's choice (Eq. 8)
  bool low_corrected = false;   // the low correction replaced this step's action (Eq. 10)
  bool stop = false;            // C ended the segment at this step (Eq. 12)
};

// What the runner knows about one low-level step besides the scene after it.
struct StepRecordInput {
  double steering = 0;        // executed steering [rad], after any safety correction
  double acceleration = 0;    // executed acceleration command [m/s^2], after any correction
  double scoring_reward = 0;  // the env's reward: Eq. 20 without the K terms
  // The reward the method trained on (Eq. 20 with the K terms); unset: equal to scoring_reward.
  std::optional<double> training_reward = std::nullopt;
  double period = 0.1;  // the control period T_l of this step [s], > 0
  // The lane the guidance steers to; kCurrentLane (a method without guidance): the ego's lane.
  int target_lane = kCurrentLane;
  SafetyRecord safety{};

  static constexpr int kCurrentLane = -1;
};

// One step as steps.csv records it (the data of the paper's Figs. 4-6).
struct StepSample {
  std::int64_t step = 0;     // 0-based index within the episode
  double time_s = 0;         // scene time() after the step
  double speed = 0;          // ego speed [m/s]
  double acceleration = 0;   // executed, signed [m/s^2]
  double steering = 0;       // executed, signed [rad]
  double centre_offset = 0;  // signed ego_centre_offset() [m]; CDD is its absolute value
  double heading = 0;        // the ego's heading relative to its lane's direction, in [-pi, pi)
  double ttc_current = 0;    // TTC to the leader in the current lane, capped [s]
  double ttc_target = 0;     // TTC to the leader in the target lane, capped [s]
  int lane = 0;              // ego lane after the step
  int target_lane = 0;
  bool collision = false;  // a collision counted at this step
  double scoring_reward = 0;
  double training_reward = 0;  // with the K terms of Eq. 20, where the method trains on them
  SafetyRecord safety{};
};

struct EpisodeMetricsOptions {
  double ttc_cap = 10.0;          // [s], the paper's cap; > 0
  double settle_fraction = 0.25;  // of the lane width, in (0, 0.5]; see "Lane changes" above
  bool keep_samples = false;      // keep every StepSample of the episode for samples()
};

class MTHRL_API EpisodeMetrics {
 public:
  using StepSink = std::function<void(const StepSample&)>;

  // Throws std::invalid_argument naming the option when one is out of range.
  explicit EpisodeMetrics(const EpisodeMetricsOptions& options = {});

  // Starts an episode on the scene right after reset; clears everything from the last one.
  void begin(const DrivingScene& scene);
  // Adds one low-level step. Throws std::logic_error before begin(), std::invalid_argument for a
  // period that is not > 0 or a target lane that is neither kCurrentLane nor a lane of the scene.
  void record_step(const DrivingScene& scene_after, const StepRecordInput& in);
  // The summary of the steps so far (callable mid-episode). Throws std::logic_error with no step.
  EpisodeSummary finish() const;

  // Called with each step's sample inside record_step(); an empty function turns it off.
  void set_step_sink(StepSink sink) { sink_ = std::move(sink); }
  // This episode's samples when keep_samples is set, else empty.
  std::span<const StepSample> samples() const { return samples_; }
  std::int64_t steps() const { return sums_.steps; }
  const EpisodeMetricsOptions& options() const { return options_; }

  // The episode's accumulators so far (not the samples: a checkpoint mid-episode is taken in
  // training, which keeps none), for a resume in the middle of an episode (mthrl/rl/state_io.hpp).
  void visit_state(rl::StateVisitor& v);

 private:
  EpisodeMetricsOptions options_;
  StepSink sink_;
  std::vector<StepSample> samples_;
  bool started_ = false;
  // Sums over the steps of the episode, in one struct so that begin() clears them all at once.
  struct Sums {
    std::int64_t steps = 0;
    double time = 0, tr = 0, tr_train = 0;
    double speed = 0, steering = 0, acceleration = 0, offset = 0;
    double ttc_current = 0, ttc_target = 0;
    std::int64_t collisions = 0;
    double risk_low = 0;
    std::int64_t high_corrected = 0, low_corrected = 0, safety_stops = 0;
    std::int64_t lane_changes = 0;  // settled ones (below)
  };
  Sums sums_;
  bool in_collision_ = false;
  // Lane changes: the reference lane, and the ego's latest lane.
  int reference_lane_ = 0, lane_ = 0;
};

}  // namespace mthrl::metrics
