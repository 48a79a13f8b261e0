#pragma once
// Policy: the interface of policy plugins (plugins/policies/*), learned or rule-based, usable at
// either level of the hierarchy.
//
// The runner drives a policy in four calls:
//
//   policy->setup(PolicySetup{...});          // once: spaces, discount, seed
//   policy->act(observation, mode, out);      // every decision
//   policy->observe(transition);              // every experienced transition (learners store it)
//   policy->update();                         // after each observe(): the learner decides, from
//                                             // its own schedule, whether and how much to train
//
// and, for resume, save_state()/load_state() carry EVERYTHING that changes during training
// (networks, targets, optimiser moments, replay buffer, RNG streams, counters), so that a resumed
// run is bit-identical to an uninterrupted one.
//
// Action shapes. One PolicyOutput covers every kind of action:
//   - discrete (DQN, discrete guidance): `option`, and `q_values` for every option;
//   - continuous (TD3, PPO, SAC, rule controllers): `continuous`, in physical units;
//   - hybrid (P-AC): `option`, `params` = the parameters of ALL options (K blocks, one per
//     option, laid out by ParamLayout::of(PolicySetup::option_params), param_layout.hpp), and
//     `q_values` for every option, and `mean_params`, the parameters of every option without
//     exploration noise: the safety correction (Eq. 8-9) compares the options by them.
//
// Capabilities beyond these calls, which a runner or a safety module finds by dynamic_cast, are
// declared beside this header: SceneConsumer (scene_consumer.hpp: acts on the scene and the
// guidance), BootstrapTarget (bootstrap_target.hpp: a replaceable critic target), TargetPolicy
// (target_policy.hpp: decisions of the target networks) and ActionValueQuery
// (action_value.hpp: Q(z, a) of given actions).

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "mthrl/bounds.hpp"
#include "mthrl/param_layout.hpp"
#include "mthrl/plugin.hpp"

namespace mthrl {

enum class ActMode {
  kExplore,  // training: with exploration noise / sampling
  kGreedy,   // evaluation: deterministic
};

// What a policy acts on and outputs, given by the runner before use.
struct PolicySetup {
  std::size_t observation_size = 0;
  // Discrete options (0: no discrete part).
  int options = 0;
  // Hybrid actions: the parameter bounds of each option (size == options); empty otherwise. Their
  // sizes give the ParamLayout of PolicyOutput::params.
  std::vector<Bounds> option_params{};
  // Continuous actions: their bounds; empty for purely discrete or hybrid policies.
  Bounds continuous{};
  std::uint64_t seed = 0;  // the policy derives all its random streams from this
};

struct PolicyOutput {
  int option = -1;                    // -1 when there is no discrete part
  std::vector<double> params{};       // hybrid: parameters of all options (ParamLayout)
  std::vector<double> mean_params{};  // hybrid: the same without exploration noise (mu^h(s))
  std::vector<double> continuous{};   // continuous actions, physical units
  std::vector<double> q_values{};     // one per option where the policy has them

  // Makes this a continuous-only output of n values (no option, parameters or Q values) and
  // returns those values for the policy to fill in.
  std::span<double> continuous_only(std::size_t n) {
    option = -1;
    params.clear();
    mean_params.clear();
    q_values.clear();
    continuous.resize(n);
    return continuous;
  }
};

// One transition, as experienced. `action` is what was executed (after any safety correction).
// For a high-level (semi-Markov) transition `steps` is the number of low-level steps it lasted,
// so the learner discounts the bootstrap by gamma^steps.
struct Transition {
  std::span<const float> observation{};
  PolicyOutput action{};
  double reward = 0;
  std::span<const float> next_observation{};
  bool terminated = false;  // no bootstrap
  bool truncated = false;   // time limit: bootstrap, but the episode ends
  int steps = 1;
};

// Statistics of the last update() for logs (losses, learning rates, ...); empty when no update
// was due.
struct UpdateStats {
  int updates = 0;  // gradient steps taken by this call
  std::vector<std::pair<std::string, double>> values;
};

class MTHRL_API Policy : public PluginObject {
 public:
  ~Policy() override;

  // Fixes spaces and seed; called once before anything else. Throws std::invalid_argument when
  // the policy cannot act in these spaces (e.g. a discrete-only learner given no options).
  virtual void setup(const PolicySetup& setup);
  virtual void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) = 0;

  // Learning. Rule-based policies keep these defaults (they learn nothing).
  virtual void observe(const Transition& transition);
  virtual UpdateStats update();
  virtual bool learns() const { return false; }

  // Full training state, for bit-exact resume. The default (for stateless policies) writes and
  // reads nothing.
  virtual void save_state(std::ostream& out) const;
  virtual void load_state(std::istream& in);
};

}  // namespace mthrl
