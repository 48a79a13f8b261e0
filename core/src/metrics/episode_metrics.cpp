#include "mthrl/metrics/episode_metrics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace mthrl::metrics {
namespace {

void check_options(const EpisodeMetricsOptions& o) {
  if (!(o.ttc_cap > 0) || !std::isfinite(o.ttc_cap)) {
    throw std::invalid_argument(
        fmt::format("metrics: ttc_cap is {}, must be a finite number > 0", o.ttc_cap));
  }
  if (!(o.settle_fraction > 0 && o.settle_fraction <= 0.5)) {
    throw std::invalid_argument(
        fmt::format("metrics: settle_fraction is {}, must lie in (0, 0.5]", o.settle_fraction));
  }
}

}  // namespace

EpisodeMetrics::EpisodeMetrics(const EpisodeMetricsOptions& options) : options_(options) {
  check_options(options_);
}

void EpisodeMetrics::begin(const DrivingScene& scene) {
  started_ = true;
  samples_.clear();
  steps_ = 0;
  time_ = tr_ = tr_train_ = 0;
  speed_ = steering_ = acceleration_ = offset_ = 0;
  ttc_current_ = ttc_target_ = 0;
  collisions_ = 0;
  risk_low_ = 0;
  high_corrected_ = low_corrected_ = safety_stops_ = 0;
  in_collision_ = scene.violation().collision;
  lane_changes_ = 0;
  reference_lane_ = lane_ = scene.ego().lane;
}

void EpisodeMetrics::record_step(const DrivingScene& scene, const StepRecordInput& in) {
  if (!started_) throw std::logic_error("metrics: record_step() before begin()");
  if (!(in.period > 0) || !std::isfinite(in.period)) {
    throw std::invalid_argument(
        fmt::format("metrics: step period is {}, must be a finite number > 0", in.period));
  }
  const VehicleState& ego = scene.ego();
  const int target = in.target_lane == StepRecordInput::kCurrentLane ? ego.lane : in.target_lane;
  if (target < 0 || target >= scene.lane_count()) {
    throw std::invalid_argument(fmt::format("metrics: target lane {} outside 0..{}", in.target_lane,
                                            scene.lane_count() - 1));
  }
  StepSample s{.step = steps_,
               .time_s = scene.time(),
               .speed = ego.speed,
               .acceleration = in.acceleration,
               .steering = in.steering,
               .centre_offset = scene.ego_centre_offset(),
               .ttc_current = scene.ttc_to_leader(ego.lane, options_.ttc_cap),
               .ttc_target = scene.ttc_to_leader(target, options_.ttc_cap),
               .lane = ego.lane,
               .target_lane = target,
               .collision = false,
               .scoring_reward = in.scoring_reward,
               .training_reward = in.training_reward.value_or(in.scoring_reward),
               .safety = in.safety};

  // Sums of the per-step metrics.
  ++steps_;
  time_ += in.period;
  tr_ += in.period * in.scoring_reward;
  tr_train_ += in.period * in.training_reward.value_or(in.scoring_reward);
  speed_ += s.speed;
  steering_ += std::abs(s.steering);
  acceleration_ += std::abs(s.acceleration);
  offset_ += std::abs(s.centre_offset);
  ttc_current_ += s.ttc_current;
  ttc_target_ += s.ttc_target;
  risk_low_ += in.safety.risk_low;
  high_corrected_ += in.safety.high_corrected ? 1 : 0;
  low_corrected_ += in.safety.low_corrected ? 1 : 0;
  safety_stops_ += in.safety.stop ? 1 : 0;

  // A collision counts at its onset only.
  const bool colliding = scene.violation().collision;
  s.collision = colliding && !in_collision_;
  if (s.collision) ++collisions_;
  in_collision_ = colliding;

  // A lane change counts once the ego has settled near the new lane's centreline.
  lane_ = ego.lane;
  if (lane_ != reference_lane_ &&
      std::abs(s.centre_offset) <= options_.settle_fraction * scene.lane_width(lane_)) {
    lane_changes_ += std::abs(lane_ - reference_lane_);
    reference_lane_ = lane_;
  }

  if (options_.keep_samples) samples_.push_back(s);
  if (sink_) sink_(s);
}

EpisodeSummary EpisodeMetrics::finish() const {
  if (steps_ == 0) throw std::logic_error("metrics: finish() on an episode without a step");
  const double n = static_cast<double>(steps_);
  // A change still under way at the end of the episode counts too.
  const std::int64_t lane_changes = lane_changes_ + std::abs(lane_ - reference_lane_);
  return {.tr = tr_,
          .ds = speed_ / n,
          .tlc = static_cast<double>(lane_changes),
          .as = steering_ / n,
          .aa = acceleration_ / n,
          .cdd = offset_ / n,
          .cr_step = static_cast<double>(collisions_) / n,
          .cr_episode = collisions_ > 0 ? 1.0 : 0.0,
          .ttc_c = ttc_current_ / n,
          .ttc_t = ttc_target_ / n,
          .tr_train = tr_train_,
          .steps = steps_,
          .time_s = time_,
          .k_low = risk_low_ / n,
          .high_corrected = static_cast<double>(high_corrected_) / n,
          .low_corrected = static_cast<double>(low_corrected_) / n,
          .safety_stops = static_cast<double>(safety_stops_)};
}

}  // namespace mthrl::metrics
