#pragma once
// SacLearner: soft actor-critic (Haarnoja et al. 2018) with a tanh-squashed Gaussian actor, twin
// critics and automatic temperature: the learner of Skill-Critic. Works in the unit action box
// like td3 (rl::ActionScaling).
//
// Per gradient step, on a batch (z, a, r, z', d, n) of the replay, with eps ~ N(0, I):
//   actor:   [m, l] = f(z), l clipped to [-20, 2], u = m + e^l eps, a = tanh(u),
//            log pi(a|z) = log N(u; m, e^2l) - sum_j log(1 - tanh(u_j)^2)
//   target:  V = min_i Q_i'(z', a') - alpha log pi(a'|z'),  a' ~ pi(.|z')  (BootstrapHook seams)
//            y = r + gamma^n (1 - d) V
//   critics: Adam on sum_i MSE(Q_i(z, a), y), then Polyak targets
//   actor:   Adam on mean(alpha log pi(a~|z) - min_i Q_i(z, a~)), critics frozen
//   alpha:   Adam on -log(alpha) mean(log pi(a~|z) + H_target), H_target = -dim(a) by default
// Acting: uniform actions for the first train.start transitions, then a ~ pi; greedy tanh(m).

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "mthrl/nn/nn.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/action_scaling.hpp"
#include "mthrl/rl/bootstrap_hook.hpp"
#include "mthrl/rl/critic_ensemble.hpp"
#include "mthrl/rl/net_keys.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/tagged_replay.hpp"
#include "mthrl/rl/target_sync.hpp"
#include "mthrl/rl/train_cadence.hpp"

namespace mthrl::sac {

struct SacOptions {
  nn::MlpSpec actor;   // hidden widths and activation; input/output sizes are set in setup()
  nn::MlpSpec critic;  // likewise
  nn::AdamOptions actor_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  nn::AdamOptions critic_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  nn::AdamOptions alpha_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  double actor_grad_clip = 0;  // global gradient-norm clips; 0: none
  double critic_grad_clip = 0;
  double gamma = 0.99;
  int batch_size = 256;
  std::int64_t buffer_capacity = 100'000;
  rl::TrainCadence cadence = {.start = 1000, .every = 1, .gradient_steps = 1};
  rl::TargetSync target = {.mode = rl::TargetMode::kPolyak, .tau = 0.005};
  double initial_alpha = 1.0;
  bool auto_alpha = true;
  std::optional<double> target_entropy;  // default -dim(a)
};

class SacLearner : public Policy, public rl::BootstrapTarget {
 public:
  explicit SacLearner(const SacOptions& options) : options_(options) {}

  void setup(const PolicySetup& setup) override;
  void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) override;
  void observe(const Transition& transition) override;
  UpdateStats update() override;
  bool learns() const override { return true; }
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;
  void set_bootstrap_hook(rl::BootstrapHook hook) override { hook_ = std::move(hook); }

  // ---- The pieces of a gradient step, public for tests ----
  const rl::TaggedBatch& sample_batch();
  void compute_targets(const rl::TaggedBatch& batch, nn::Matrix& y);
  double train_critics(const rl::TaggedBatch& batch, const nn::Matrix& y);
  // Actor step, then (with auto_alpha) temperature step; returns the actor loss before it.
  double train_actor_and_alpha(const rl::TaggedBatch& batch);

  nn::Mlp& actor() { return *actor_; }
  rl::CriticEnsemble& critics() { return *critics_; }
  double alpha() const;

 private:
  // Records a ~ pi(.|z) on `tape`: returns a, sets *log_prob (B x 1). eps from `rng`.
  nn::Var sample_action(nn::Tape& tape, nn::Var z, rl::Rng& rng, nn::Var* log_prob);

  SacOptions options_;
  rl::ActionScaling scaling_;
  int action_size_ = 0;
  double target_entropy_ = 0;
  std::optional<nn::Mlp> actor_;
  std::unique_ptr<nn::Adam> actor_adam_;
  std::unique_ptr<rl::CriticEnsemble> critics_;
  nn::Parameter log_alpha_{"log_alpha", 1, 1};
  std::unique_ptr<nn::Adam> alpha_adam_;
  std::unique_ptr<rl::TaggedReplay> replay_;
  rl::Rng explore_rng_, replay_rng_, update_rng_;
  rl::BootstrapHook hook_;
  std::int64_t observed_ = 0;
  std::int64_t updates_ = 0;

  nn::Tape act_tape_, target_tape_, critic_tape_, actor_tape_, alpha_tape_;
  rl::TaggedBatch batch_;
  nn::Matrix eps_, next_obs_, next_action_, next_value_, discount_, y_, act_in_, entropy_gap_;
  std::vector<float> unit_;
};

const PluginDescriptor& describe();

}  // namespace mthrl::sac
