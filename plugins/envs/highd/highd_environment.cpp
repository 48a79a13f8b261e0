#include "highd_environment.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "highd_state.hpp"
#include "mthrl/driving/math.hpp"
#include "mthrl/driving/paper_observation.hpp"
#include "mthrl/driving/paper_reward.hpp"
#include "mthrl/nn/archive.hpp"

namespace highd {

HighdEnvironment::HighdEnvironment(const HighdConfig& config)
    : config_(config),
      spec_(mthrl::driving::driving_env_spec(config.action, mthrl::driving::kPaperObservationSize,
                                             config.policy_frequency, config.duration)),
      max_steps_(
          static_cast<std::int64_t>(std::ceil(config.duration * config.policy_frequency - 1e-9))) {
  if (!std::filesystem::is_directory(config.path)) {
    throw std::invalid_argument("highd: " + config.path + " is not a directory");
  }
}

void HighdEnvironment::reset(std::uint64_t seed) {
  if (!index_) index_.emplace(config_);
  episode_ = index_->choose(seed);
  traffic_.emplace(index_->load(episode_.recording), episode_.track, config_);
  const double limit = traffic_->recording().meta.speed_limit;
  scene_.reset(&traffic_->frame(), limit > 0 ? limit : config_.speed_limit);
  ego_shape_ = traffic_->ego_start();
  ego_ = {ego_shape_.x, ego_shape_.y, ego_shape_.heading, ego_shape_.speed};
  last_command_ = {};
  steps_ = 0;
  time_ = 0;
  refresh();
}

mthrl::VehicleState HighdEnvironment::ego_vehicle() const {
  mthrl::VehicleState ego = ego_shape_;
  ego.x = ego_.x, ego.y = ego_.y, ego.heading = ego_.heading, ego.speed = ego_.speed;
  ego.crashed = false;  // the scene latches collisions
  if (steps_ > 0) {
    ego.acceleration = last_command_.acceleration;
    ego.lateral_acceleration =
        ego_.speed * mthrl::driving::bicycle_yaw_rate(bicycle_, ego_.speed, last_command_.steering);
  }
  return ego;
}

void HighdEnvironment::refresh() {
  const mthrl::VehicleState ego = ego_vehicle();
  traffic_->advance(time_, ego, others_);
  scene_.update(ego, others_, time_);
}

void HighdEnvironment::save_state(std::ostream& out) const {
  HighdState state;
  if (traffic_) {
    state = {.has_episode = true,
             .episode = episode_,
             .ego = ego_,
             .last_command = last_command_,
             .steps = steps_,
             .time = time_,
             .traffic_time = traffic_->time(),
             .tracks = traffic_->dynamic_state(),
             .others = others_};
  }
  write_highd_state(state, out);
}

void HighdEnvironment::load_state(std::istream& in) {
  const HighdState state = read_highd_state(in);
  if (!state.has_episode) {
    traffic_.reset();
    return;
  }
  // Everything that can fail, before anything changes: the recording, the track, the traffic.
  std::shared_ptr<const LoadedRecording> loaded;
  try {
    if (!index_) index_.emplace(config_);
    loaded = index_->load(state.episode.recording);
    const int tracks = static_cast<int>(loaded->recording.tracks.size());
    if (state.episode.track < 1 || state.episode.track > tracks) {
      throw std::invalid_argument("track " + std::to_string(state.episode.track) +
                                  " is not in recording " +
                                  std::to_string(state.episode.recording));
    }
    ReplayTraffic(loaded, state.episode.track, config_).restore(state.traffic_time, state.tracks);
  } catch (const std::exception& e) {
    throw mthrl::nn::ArchiveError("highd env state", e.what());
  }
  episode_ = state.episode;
  traffic_.reset();
  traffic_.emplace(loaded, episode_.track, config_);
  traffic_->restore(state.traffic_time, state.tracks);
  const double limit = traffic_->recording().meta.speed_limit;
  scene_.reset(&traffic_->frame(), limit > 0 ? limit : config_.speed_limit);
  ego_shape_ = traffic_->ego_start();
  ego_ = state.ego;
  last_command_ = state.last_command;
  steps_ = state.steps;
  time_ = state.time;
  others_ = state.others;
  scene_.update(ego_vehicle(), others_, time_);
}

mthrl::StepResult HighdEnvironment::step(std::span<const double> action) {
  if (!traffic_) throw std::logic_error("highd: step() before the first reset()");
  const mthrl::driving::BicycleCommand command =
      mthrl::driving::action_command(action, config_.action, "highd");
  const int frames = config_.simulation_frequency / config_.policy_frequency;
  const double dt = 1.0 / config_.simulation_frequency;
  for (int f = 0; f < frames; ++f) {
    mthrl::driving::BicycleCommand applied = command;  // each frame clips a copy
    mthrl::driving::clip_command(bicycle_, ego_.speed, scene_.ego().crashed, &applied);
    mthrl::driving::bicycle_step(bicycle_, applied, dt, &ego_);
  }
  ++steps_;
  time_ = static_cast<double>(steps_) / config_.policy_frequency;
  const mthrl::driving::BicycleCommand previous = last_command_;  // zero before the first step
  last_command_ = command;
  refresh();

  const mthrl::Violation violation = scene_.violation();
  mthrl::driving::PaperRewardInput in;
  in.violation = violation.any();
  in.speed = ego_.speed;
  in.steering = command.steering;
  in.acceleration = command.acceleration;
  in.last_steering = previous.steering;
  in.last_acceleration = previous.acceleration;
  mthrl::StepResult result;
  result.reward = mthrl::driving::paper_reward(config_.reward, in);
  result.terminated = violation.collision || (config_.terminate_off_road && violation.off_road);
  result.truncated = steps_ >= max_steps_ || ego_.x >= traffic_->frame().length() ||
                     time_ >= traffic_->log_duration();
  result.elapsed_steps = steps_;
  return result;
}

void HighdEnvironment::observe(std::span<double> out) const {
  mthrl::driving::check_observation_buffer(out.size(), spec_, "highd");
  const mthrl::driving::PaperObservation obs =
      mthrl::driving::paper_observation(scene_, config_.observation);
  std::copy(obs.begin(), obs.end(), out.begin());
}

void HighdEnvironment::observe_normalised(std::span<float> out) const {
  mthrl::driving::check_observation_buffer(out.size(), spec_, "highd");
  mthrl::driving::normalise_paper_observation(
      mthrl::driving::paper_observation(scene_, config_.observation), scene_,
      config_.observation_road_length, config_.observation, out);
}

}  // namespace highd
