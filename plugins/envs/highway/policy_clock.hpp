#pragma once
// highway-env's AbstractEnv.step timing: a policy step advances `time` by 1 / policy_frequency
// and runs int(sim_frequency // policy_frequency) frames of 1 / sim_frequency; the ego command is
// applied on the first frame of each policy step (frame counter % frames == 0) and then held.

#include <cstdint>

#include "mthrl/driving/bicycle.hpp"
#include "simulation.hpp"

namespace highway {

class PolicyClock {
 public:
  PolicyClock(int sim_frequency, int policy_frequency)
      : sim_frequency_(sim_frequency),
        policy_frequency_(policy_frequency),
        frames_per_step_(sim_frequency / policy_frequency) {}

  int frames_per_step() const { return frames_per_step_; }
  double dt() const { return 1.0 / sim_frequency_; }
  double time() const { return time_; }
  std::int64_t frames() const { return frames_; }
  void reset() { time_ = 0, frames_ = 0; }
  // Continues from a saved time and frame count (a resumed env).
  void restore(double time, std::int64_t frames) { time_ = time, frames_ = frames; }

  // One policy step; `on_frame()` runs after every frame (for per-frame recording).
  template <class OnFrame>
  void step(Simulation& sim, const mthrl::driving::BicycleCommand& ego_command,
            OnFrame&& on_frame) {
    time_ += 1.0 / policy_frequency_;
    for (int f = 0; f < frames_per_step_; ++f) {
      if (frames_ % frames_per_step_ == 0) sim.vehicle(0).command = ego_command;
      sim.frame(dt());
      ++frames_;
      on_frame();
    }
  }
  void step(Simulation& sim, const mthrl::driving::BicycleCommand& ego_command) {
    step(sim, ego_command, [] {});
  }

 private:
  int sim_frequency_, policy_frequency_, frames_per_step_;
  double time_ = 0;
  std::int64_t frames_ = 0;
};

}  // namespace highway
