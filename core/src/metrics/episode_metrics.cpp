#include "mthrl/metrics/episode_metrics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "mthrl/driving/math.hpp"
#include "mthrl/rl/state_io.hpp"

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
  sums_ = {};
  in_collision_ = scene.violation().collision;
  reference_lane_ = lane_ = scene.ego().lane;
}

void EpisodeMetrics::visit_state(rl::StateVisitor& v) {
  v.flag("started", started_);
  v.integer("steps", sums_.steps);
  for (const auto& [name, value] : {std::pair{"time", &sums_.time},
                                    {"tr", &sums_.tr},
                                    {"tr_train", &sums_.tr_train},
                                    {"speed", &sums_.speed},
                                    {"steering", &sums_.steering},
                                    {"acceleration", &sums_.acceleration},
                                    {"offset", &sums_.offset},
                                    {"ttc_current", &sums_.ttc_current},
                                    {"ttc_target", &sums_.ttc_target},
                                    {"risk_low", &sums_.risk_low}}) {
    v.real(name, *value);
  }
  for (const auto& [name, value] : {std::pair{"collisions", &sums_.collisions},
                                    {"high_corrected", &sums_.high_corrected},
                                    {"low_corrected", &sums_.low_corrected},
                                    {"safety_stops", &sums_.safety_stops},
                                    {"lane_changes", &sums_.lane_changes}}) {
    v.integer(name, *value);
  }
  v.flag("in_collision", in_collision_);
  v.integer("reference_lane", reference_lane_);
  v.integer("lane", lane_);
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
  StepSample s{
      .step = sums_.steps,
      .time_s = scene.time(),
      .speed = ego.speed,
      .acceleration = in.acceleration,
      .steering = in.steering,
      .centre_offset = scene.ego_centre_offset(),
      .heading = driving::wrap_to_pi(
          ego.heading - scene.lane_heading(ego.lane, scene.to_frenet(ego.lane, ego.x, ego.y).s)),
      .ttc_current = scene.ttc_to_leader(ego.lane, options_.ttc_cap),
      .ttc_target = scene.ttc_to_leader(target, options_.ttc_cap),
      .lane = ego.lane,
      .target_lane = target,
      .collision = false,
      .scoring_reward = in.scoring_reward,
      .training_reward = in.training_reward.value_or(in.scoring_reward),
      .safety = in.safety};

  // Sums of the per-step metrics.
  ++sums_.steps;
  sums_.time += in.period;
  sums_.tr += in.period * in.scoring_reward;
  sums_.tr_train += in.period * in.training_reward.value_or(in.scoring_reward);
  sums_.speed += s.speed;
  sums_.steering += std::abs(s.steering);
  sums_.acceleration += std::abs(s.acceleration);
  sums_.offset += std::abs(s.centre_offset);
  sums_.ttc_current += s.ttc_current;
  sums_.ttc_target += s.ttc_target;
  sums_.risk_low += in.safety.risk_low;
  sums_.high_corrected += in.safety.high_corrected ? 1 : 0;
  sums_.low_corrected += in.safety.low_corrected ? 1 : 0;
  sums_.safety_stops += in.safety.stop ? 1 : 0;

  // A collision counts at its onset only.
  const bool colliding = scene.violation().collision;
  s.collision = colliding && !in_collision_;
  if (s.collision) ++sums_.collisions;
  in_collision_ = colliding;

  // A lane change counts once the ego has settled near the new lane's centreline.
  lane_ = ego.lane;
  if (lane_ != reference_lane_ &&
      std::abs(s.centre_offset) <= options_.settle_fraction * scene.lane_width(lane_)) {
    sums_.lane_changes += std::abs(lane_ - reference_lane_);
    reference_lane_ = lane_;
  }

  if (options_.keep_samples) samples_.push_back(s);
  if (sink_) sink_(s);
}

EpisodeSummary EpisodeMetrics::finish() const {
  if (sums_.steps == 0) throw std::logic_error("metrics: finish() on an episode without a step");
  const double n = static_cast<double>(sums_.steps);
  // A change still under way at the end of the episode counts too.
  const std::int64_t lane_changes = sums_.lane_changes + std::abs(lane_ - reference_lane_);
  return {.tr = sums_.tr,
          .ds = sums_.speed / n,
          .tlc = static_cast<double>(lane_changes),
          .as = sums_.steering / n,
          .aa = sums_.acceleration / n,
          .cdd = sums_.offset / n,
          .cr_step = static_cast<double>(sums_.collisions) / n,
          .cr_episode = sums_.collisions > 0 ? 1.0 : 0.0,
          .ttc_c = sums_.ttc_current / n,
          .ttc_t = sums_.ttc_target / n,
          .tr_train = sums_.tr_train,
          .steps = sums_.steps,
          .time_s = sums_.time,
          .k_low = sums_.risk_low / n,
          .high_corrected = static_cast<double>(sums_.high_corrected) / n,
          .low_corrected = static_cast<double>(sums_.low_corrected) / n,
          .safety_stops = static_cast<double>(sums_.safety_stops)};
}

}  // namespace mthrl::metrics
