#pragma once
// Env: the interface of environment plugins (plugins/envs/*). Shaped after EnvPool/Gymnasium:
// reset(seed) then step(action); every step reports terminated and truncated separately, with the
// elapsed step count, so learners never bootstrap through a time limit as if it were terminal.

#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "mthrl/bounds.hpp"
#include "mthrl/plugin.hpp"
#include "mthrl/scene.hpp"

namespace mthrl {

struct EnvSpec {
  std::size_t observation_size = 0;  // length of observe() / observe_normalised()
  Bounds action;                     // the action step() accepts, in physical units
  std::vector<std::string> action_names;
  double control_period = 0.1;  // seconds of simulated time per step()
  double max_episode_time = 0;  // truncation horizon [s]
};

// The outcome of one step().
struct StepResult {
  double reward = 0;
  bool terminated = false;  // a terminal state (collision, ...): do not bootstrap
  bool truncated = false;   // time limit: bootstrap from the next state
  std::int64_t elapsed_steps = 0;
  bool done() const { return terminated || truncated; }
};

class MTHRL_API Env : public PluginObject {
 public:
  ~Env() override;

  virtual const EnvSpec& spec() const = 0;
  // Starts a new episode. The same seed gives the same episode.
  virtual void reset(std::uint64_t seed) = 0;
  // Advances by one control period. Throws std::invalid_argument on a NaN/inf or wrong-size
  // action, leaving the state untouched.
  virtual StepResult step(std::span<const double> action) = 0;
  // The raw state vector (physical units) and its normalised view for networks.
  virtual void observe(std::span<double> out) const = 0;
  virtual void observe_normalised(std::span<float> out) const = 0;
  virtual const DrivingScene& scene() const = 0;

  // The full dynamic state (everything reset() and step() change), for a bit-exact resume: an
  // env built from the same config that load_state()s it continues exactly as this one would.
  // Envs list their fields once in a visit_state() walked by rl::write_state / rl::read_state
  // (mthrl/rl/state_io.hpp). load_state throws nn::ArchiveError, naming the source and the
  // problem, for a truncated, corrupt or mismatched state, and then leaves the env as it was. The
  // defaults throw std::logic_error: an env without them cannot take part in a resumable run.
  virtual void save_state(std::ostream& out) const;
  virtual void load_state(std::istream& in);
};

}  // namespace mthrl
