#pragma once
// The `highd` Env: an RL ego inserted at a logged track's initial state into the replay of a highD
// recording. One step() is one control period (1 / policy_frequency s): the action [steering
// (rad), acceleration (m/s^2)] is clipped to the configured box and integrated by the kinematic
// bicycle of the highway env (mthrl/driving/bicycle.hpp) over simulation_frequency /
// policy_frequency frames; then the logged vehicles move to the new time (replay_traffic.hpp).
// Observation and reward are the highway env's paper ones (mthrl/driving/paper_*.hpp).
//
// An episode terminates on a collision, or off road when terminate_off_road; it is truncated when
// the ego reaches the end of the section, at the end of the log, or after `duration`.

#include <cstdint>
#include <memory>
#include <optional>

#include "highd_config.hpp"
#include "mthrl/driving/bicycle.hpp"
#include "mthrl/env.hpp"
#include "recording_index.hpp"
#include "replay_scene.hpp"
#include "replay_traffic.hpp"

namespace highd {

class HighdEnvironment final : public mthrl::Env {
 public:
  // Checks that the recordings' directory exists, and reads nothing (so that `mthrl validate`,
  // which makes every plugin object, stays fast): the first reset() indexes the directory
  // (RecordingIndex) and loads its episode's recording. scene() must not be queried before.
  explicit HighdEnvironment(const HighdConfig& config);

  const mthrl::EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed) override;
  mthrl::StepResult step(std::span<const double> action) override;
  void observe(std::span<double> out) const override;
  void observe_normalised(std::span<float> out) const override;
  const mthrl::DrivingScene& scene() const override { return scene_; }
  // The episode in progress (highd_state.hpp); load_state reloads its recording from `path`.
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

  // The episode's ego (recording and track ids) and its traffic.
  const EgoChoice& episode() const { return episode_; }
  const ReplayTraffic& traffic() const { return *traffic_; }

 private:
  // The ego as the scene holds it, from its bicycle state and last command.
  mthrl::VehicleState ego_vehicle() const;
  void refresh();

  HighdConfig config_;
  mthrl::EnvSpec spec_;
  std::optional<RecordingIndex> index_;  // made by the first reset()
  EgoChoice episode_;
  std::optional<ReplayTraffic> traffic_;
  ReplayScene scene_;
  mthrl::driving::BicycleParams bicycle_;
  mthrl::driving::BicycleState ego_;
  mthrl::VehicleState ego_shape_;  // the ego track's size
  mthrl::driving::BicycleCommand last_command_;
  std::vector<mthrl::VehicleState> others_;
  std::int64_t steps_ = 0, max_steps_ = 0;
  double time_ = 0;
};

}  // namespace highd
