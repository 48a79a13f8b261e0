#include "environment.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "env_state.hpp"
#include "highway_env_reward.hpp"
#include "kinematics_observation.hpp"
#include "mthrl/driving/math.hpp"
#include "mthrl/driving/paper_observation.hpp"
#include "mthrl/driving/paper_reward.hpp"
#include "spawn.hpp"

namespace highway {
namespace {

mthrl::EnvSpec make_spec(const HighwayConfig& c) {
  return mthrl::driving::driving_env_spec(c.action,
                                          c.observation == ObservationModel::kPaper
                                              ? mthrl::driving::kPaperObservationSize
                                              : kKinematicsRows * kKinematicsFeatures,
                                          c.policy_frequency, c.duration);
}

}  // namespace

HighwayEnvironment::HighwayEnvironment(const HighwayConfig& config)
    : config_(config),
      spec_(make_spec(config)),
      sim_(Road(config.lanes, config.lane_width, config.road_length, config.speed_limit),
           SimulationParams{}),
      clock_(config.simulation_frequency, config.policy_frequency),
      scene_(sim_),
      // Counting steps avoids highway-env's summed 1/policy_frequency drifting below duration
      // (ten 0.1 s steps sum to 0.9999999999999999 s).
      max_steps_(
          static_cast<std::int64_t>(std::ceil(config.duration * config.policy_frequency - 1e-9))) {
  reset(0);
}

void HighwayEnvironment::reset(std::uint64_t seed) {
  random_ = mthrl::rl::Rng(seed);
  start(config_.scenario == Scenario::kPaper
            ? spawn_paper(sim_.road(), config_.paper_traffic, config_.ego, random_)
            : spawn_highway_env(sim_.road(), config_.highway_env_traffic, config_.ego, random_));
}

void HighwayEnvironment::reset_to(std::vector<Vehicle> vehicles) {
  if (vehicles.empty()) throw std::invalid_argument("highway: reset_to needs at least the ego");
  config_.ego.apply_to(vehicles.front());
  start(std::move(vehicles));
}

void HighwayEnvironment::start(std::vector<Vehicle> vehicles) {
  sim_.reset(std::move(vehicles));
  clock_.reset();
  last_command_ = {};
  steps_ = 0;
  scene_.refresh(clock_.time());
}

mthrl::StepResult HighwayEnvironment::step(std::span<const double> action) {
  const mthrl::driving::BicycleCommand command =
      mthrl::driving::action_command(action, config_.action, "highway");
  clock_.step(sim_, command);
  ++steps_;
  scene_.refresh(clock_.time());

  mthrl::StepResult result;
  const bool off_road = !on_road(sim_, 0);
  result.reward = reward(command);
  result.terminated = sim_.vehicle(0).crashed || (config_.terminate_off_road && off_road);
  result.truncated = steps_ >= max_steps_;
  result.elapsed_steps = steps_;
  last_command_ = command;
  return result;
}

void HighwayEnvironment::save_state(std::ostream& out) const {
  const auto vehicles = sim_.vehicles();
  const EnvState state{
      {vehicles.begin(), vehicles.end()}, clock_.time(), clock_.frames(), steps_, last_command_};
  write_env_state(state, config_.lanes, out);
}

void HighwayEnvironment::load_state(std::istream& in) {
  EnvState state = read_env_state(in, config_.lanes);  // throws before anything changes
  sim_.reset(std::move(state.vehicles));
  clock_.restore(state.time, state.frames);
  steps_ = state.steps;
  last_command_ = state.last_command;
  scene_.refresh(clock_.time());
}

double HighwayEnvironment::reward(const mthrl::driving::BicycleCommand& command) const {
  if (config_.reward == RewardModel::kHighwayEnv) {
    return highway_env_reward(sim_, config_.highway_env_reward).reward;
  }
  mthrl::driving::PaperRewardInput in;
  in.violation = scene_.violation().any();
  in.speed = sim_.vehicle(0).speed;
  in.steering = command.steering;
  in.acceleration = command.acceleration;
  in.last_steering = last_command_.steering;
  in.last_acceleration = last_command_.acceleration;
  return mthrl::driving::paper_reward(config_.paper_reward, in);
}

void HighwayEnvironment::observe(std::span<double> out) const {
  mthrl::driving::check_observation_buffer(out.size(), spec_, "highway");
  if (config_.observation == ObservationModel::kPaper) {
    const mthrl::driving::PaperObservation obs =
        mthrl::driving::paper_observation(scene_, config_.paper_observation);
    std::copy(obs.begin(), obs.end(), out.begin());
  } else {
    // The Kinematics observation is defined normalised (float32), as in highway-env.
    const KinematicsObservation obs = kinematics_observation(sim_);
    std::copy(obs.begin(), obs.end(), out.begin());
  }
}

void HighwayEnvironment::observe_normalised(std::span<float> out) const {
  mthrl::driving::check_observation_buffer(out.size(), spec_, "highway");
  if (config_.observation == ObservationModel::kPaper) {
    mthrl::driving::normalise_paper_observation(
        mthrl::driving::paper_observation(scene_, config_.paper_observation), scene_,
        config_.road_length, config_.paper_observation, out);
  } else {
    const KinematicsObservation obs = kinematics_observation(sim_);
    std::copy(obs.begin(), obs.end(), out.begin());
  }
}

}  // namespace highway
