#pragma once
// The `highway` Env: the simulator, a scenario spawner, an observation and a reward model behind
// mthrl::Env. One step() is one control period (1 / policy_frequency s); the action is
// [steering (rad), acceleration (m/s^2)], clipped to the configured box and applied on the
// first frame of the step, then held (highway-env's ContinuousAction semantics in physical units).

#include <cstdint>
#include <vector>

#include "env_config.hpp"
#include "highway_scene.hpp"
#include "mthrl/env.hpp"
#include "mthrl/rl/rng.hpp"
#include "policy_clock.hpp"
#include "simulation.hpp"

namespace highway {

class HighwayEnvironment final : public mthrl::Env {
 public:
  // Starts with the episode of seed 0.
  explicit HighwayEnvironment(const HighwayConfig& config);

  const mthrl::EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed) override;
  // Starts an episode from given vehicles instead of spawning (row 0 = the ego, in highway-env's
  // list order, e.g. read_init_csv() of a highway-env *_init.csv); the ego gets this config's
  // EgoModel. The Python module replays the reference fixtures through it.
  void reset_to(std::vector<Vehicle> vehicles);
  mthrl::StepResult step(std::span<const double> action) override;
  void observe(std::span<double> out) const override;
  void observe_normalised(std::span<float> out) const override;
  const mthrl::DrivingScene& scene() const override { return scene_; }
  // Vehicles, clock, step count and last command (env_state.hpp).
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

  const Simulation& simulation() const { return sim_; }
  const HighwayConfig& config() const { return config_; }

 private:
  // The common part of reset() and reset_to(): a new episode from these vehicles.
  void start(std::vector<Vehicle> vehicles);
  double reward(const mthrl::driving::BicycleCommand& command) const;

  HighwayConfig config_;
  mthrl::EnvSpec spec_;
  Simulation sim_;
  PolicyClock clock_;
  HighwayScene scene_;
  mthrl::rl::Rng random_;
  mthrl::driving::BicycleCommand last_command_;
  std::int64_t steps_ = 0;
  std::int64_t max_steps_;  // truncation: ceil(duration * policy_frequency)
};

}  // namespace highway
