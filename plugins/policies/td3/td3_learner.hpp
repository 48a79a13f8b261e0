#pragma once
// Td3Learner: TD3 (Fujimoto et al. 2018) and, with `ddpg`, DDPG (Lillicrap et al. 2016) for
// continuous low-level control, on the nn library. Works in the unit action box (tanh actor);
// rl::ActionScaling maps to and from the setup's bounds.
//
// Per gradient step, on a batch (z, a, r, z', d, n) of the replay:
//   a~ = clip(mu'(z') + clip(N(0, sigma_t^2), +-c), -1, 1)        TD3; DDPG: a~ = mu'(z')
//   V  = min_i Q_i'(z', a~)                                       TD3: 2 critics; DDPG: 1
//   y  = r + gamma^n (1 - d) V                                    (BootstrapHook may edit z', V)
//   critics: Adam on sum_i MSE(Q_i(z, a), y)
//   every policy_delay critic steps (DDPG: every step): actor Adam on -mean Q_1(z, mu(z)) with
//   the critics frozen, then Polyak targets (actor and critics).
// Acting: uniform random actions for the first train.start transitions (warm-up), then
// mu(z) + N(0, sigma_e^2), clipped; greedy: mu(z). Truncation is not terminal: only
// Transition::terminated stops the bootstrap.

#include <cstdint>
#include <optional>

#include "mthrl/nn/nn.hpp"
#include "mthrl/rl/off_policy_actor_critic.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::td3 {

// The shared options (networks, optimisers, replay, cadence, target sync) and TD3's own.
struct Td3Options : rl::ActorCriticOptions {
  bool ddpg = false;
  double exploration_sigma = 0.1;  // fractions of the half-range (max_a)
  double target_noise = 0.2;
  double target_noise_clip = 0.5;
  int policy_delay = 2;
};

// Acting, replay, targets, critic steps and the shared state are rl::OffPolicyActorCritic's;
// this class adds the deterministic actor with its target and TD3's smoothing and delay.
class Td3Learner : public rl::OffPolicyActorCritic {
 public:
  explicit Td3Learner(const Td3Options& options)
      : OffPolicyActorCritic(options, "td3", options.ddpg ? 1 : 2), options_(options) {}

  // ---- TD3's piece of a gradient step, public for tests ----
  double train_actor(const rl::TaggedBatch& batch);  // the actor loss before the step

  nn::Mlp& actor_target() { return *actor_target_; }

 private:
  nn::MlpSpec actor_spec(int observation_size, int action_size) const override;
  void setup_more(const PolicySetup& setup) override;
  void act_unit(nn::Tape& tape, nn::Var observation, ActMode mode, std::span<float> unit) override;
  // mu'(z'), smoothed (TD3) with clipped noise from the target-noise stream.
  void next_actions(nn::Tape& tape, const nn::Matrix& next_observation,
                    nn::Matrix& next_action) override;
  // mu'(z) without smoothing.
  void target_actions(nn::Tape& tape, const nn::Matrix& observation, nn::Matrix& action) override;
  // Every policy_delay critic steps (DDPG: every step): the actor, then every target.
  std::optional<double> improve_policy(const rl::TaggedBatch& batch) override;
  void add_stats(std::vector<std::pair<std::string, double>>& values) const override;
  void visit_more(rl::StateVisitor& v) override;

  Td3Options options_;
  std::optional<nn::Mlp> actor_target_;
  rl::Rng target_rng_;
  std::int64_t actor_updates_ = 0;
};

// The plugin's descriptor (td3.cpp).
const PluginDescriptor& describe();

}  // namespace mthrl::td3
