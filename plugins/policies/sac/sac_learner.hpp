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

#include <optional>

#include "mthrl/nn/nn.hpp"
#include "mthrl/rl/off_policy_actor_critic.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::sac {

// The shared options (networks, optimisers, replay, cadence, target sync) and SAC's own.
struct SacOptions : rl::ActorCriticOptions {
  nn::AdamOptions alpha_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  double initial_alpha = 1.0;
  bool auto_alpha = true;
  std::optional<double> target_entropy;  // default -dim(a)
};

// Acting, replay, targets, critic steps and the shared state are rl::OffPolicyActorCritic's;
// this class adds the Gaussian actor, the entropy term and the temperature.
class SacLearner : public rl::OffPolicyActorCritic {
 public:
  explicit SacLearner(const SacOptions& options)
      : OffPolicyActorCritic(options, "sac", 2), options_(options) {}

  // ---- SAC's piece of a gradient step, public for tests ----
  // Actor step, then (with auto_alpha) temperature step; returns the actor loss before it.
  double train_actor_and_alpha(const rl::TaggedBatch& batch);

  double alpha() const;

 private:
  nn::MlpSpec actor_spec(int observation_size, int action_size) const override;
  void setup_more(const PolicySetup& setup) override;
  void act_unit(nn::Tape& tape, nn::Var observation, ActMode mode, std::span<float> unit) override;
  // a' ~ pi(.|z') from the update stream; keeps alpha log pi(a'|z') for correct_next_value().
  void next_actions(nn::Tape& tape, const nn::Matrix& next_observation,
                    nn::Matrix& next_action) override;
  // SAC has no target actor: the current policy's mean action tanh(m(z)).
  void target_actions(nn::Tape& tape, const nn::Matrix& observation, nn::Matrix& action) override;
  void correct_next_value(nn::Matrix& next_value) override;
  // Every critic step: the actor and alpha, then the critics' targets.
  std::optional<double> improve_policy(const rl::TaggedBatch& batch) override;
  void add_stats(std::vector<std::pair<std::string, double>>& values) const override;
  void visit_more(rl::StateVisitor& v) override;

  // Records a ~ pi(.|z) on `tape`: returns a, sets *log_prob (B x 1). eps from `rng`.
  nn::Var sample_action(nn::Tape& tape, nn::Var z, rl::Rng& rng, nn::Var* log_prob);

  SacOptions options_;
  double target_entropy_ = 0;
  nn::Parameter log_alpha_{"log_alpha", 1, 1};
  std::unique_ptr<nn::Adam> alpha_adam_;
  rl::Rng update_rng_;

  nn::Tape alpha_tape_;
  nn::Matrix eps_, entropy_term_, entropy_gap_;
};

const PluginDescriptor& describe();

}  // namespace mthrl::sac
