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

namespace mthrl::td3 {

struct Td3Options {
  bool ddpg = false;
  // Hidden widths and activation; the input and output sizes are set in setup().
  nn::MlpSpec actor = {.widths = {256, 256}, .hidden_activation = nn::Activation::kRelu};
  nn::MlpSpec critic = {.widths = {256, 256}, .hidden_activation = nn::Activation::kRelu};
  // The prototype decays both rates linearly to a quarter (LrSchedule::linear).
  nn::AdamOptions actor_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  nn::AdamOptions critic_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  double actor_grad_clip = 0;  // global gradient-norm clips; 0: none
  double critic_grad_clip = 0;
  double gamma = 0.99;
  int batch_size = 256;
  std::int64_t buffer_capacity = 100'000;
  rl::TrainCadence cadence = {.start = 1000, .every = 1, .gradient_steps = 1};
  double exploration_sigma = 0.1;  // fractions of the half-range (max_a)
  double target_noise = 0.2;
  double target_noise_clip = 0.5;
  int policy_delay = 2;
  rl::TargetSync target = {.mode = rl::TargetMode::kPolyak, .tau = 0.005};
};

class Td3Learner : public Policy, public rl::BootstrapTarget {
 public:
  explicit Td3Learner(const Td3Options& options) : options_(options) {}

  // Throws std::invalid_argument without a continuous action, or with options.
  void setup(const PolicySetup& setup) override;
  void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) override;
  void observe(const Transition& transition) override;
  UpdateStats update() override;
  bool learns() const override { return true; }
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;
  void set_bootstrap_hook(rl::BootstrapHook hook) override { hook_ = std::move(hook); }

  // ---- The pieces of a gradient step, public for tests ----
  // Samples a batch from the replay.
  const rl::TaggedBatch& sample_batch();
  // y for `batch` (B x 1), drawing the target smoothing noise from the learner's stream.
  void compute_targets(const rl::TaggedBatch& batch, nn::Matrix& y);
  double train_critics(const rl::TaggedBatch& batch, const nn::Matrix& y);
  double train_actor(const rl::TaggedBatch& batch);  // the actor loss before the step

  nn::Mlp& actor() { return *actor_; }
  nn::Mlp& actor_target() { return *actor_target_; }
  rl::CriticEnsemble& critics() { return *critics_; }
  std::int64_t observed() const { return observed_; }

 private:
  Td3Options options_;
  rl::ActionScaling scaling_;
  int action_size_ = 0;
  std::optional<nn::Mlp> actor_, actor_target_;
  std::unique_ptr<nn::Adam> actor_adam_;
  std::unique_ptr<rl::CriticEnsemble> critics_;
  std::unique_ptr<rl::TaggedReplay> replay_;
  rl::Rng explore_rng_, replay_rng_, target_rng_;
  rl::BootstrapHook hook_;
  std::int64_t observed_ = 0;
  std::int64_t critic_updates_ = 0;
  std::int64_t actor_updates_ = 0;

  // Scratch kept across steps (no allocation in the steady state).
  nn::Tape act_tape_, target_tape_, critic_tape_, actor_tape_;
  rl::TaggedBatch batch_;
  nn::Matrix next_obs_, next_action_, next_value_, discount_, y_, act_in_;
  std::vector<float> unit_;
};

// The plugin's descriptor (td3.cpp).
const PluginDescriptor& describe();

}  // namespace mthrl::td3
