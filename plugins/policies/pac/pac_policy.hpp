#pragma once
// PacPolicy: the parameterized actor-critic of MTHRL's high level (MP-DQN by default, P-DQN as an
// option). See README.md for the equations and keys.

#include <memory>
#include <optional>

#include "hybrid_critic.hpp"
#include "mthrl/nn/nn.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/rl.hpp"
#include "mthrl/target_policy.hpp"
#include "parameter_space.hpp"

namespace mthrl::pac {

enum class BoundMode { kTanh, kInvertingGradients };

struct Options {
  // Hidden widths and activations; the input and output sizes are set in setup().
  nn::MlpSpec actor = {.widths = {256, 128}, .hidden_activation = nn::Activation::kRelu};
  nn::MlpSpec critic = {.widths = {256, 128}, .hidden_activation = nn::Activation::kRelu};
  nn::AdamOptions actor_adam = {.lr = nn::LrSchedule::constant(1e-4)};
  nn::AdamOptions critic_adam = {.lr = nn::LrSchedule::constant(1e-4)};
  double actor_grad_clip = 10;  // 0: none
  double critic_grad_clip = 10;
  bool multi_pass = true;
  BoundMode bounds = BoundMode::kInvertingGradients;
  bool huber = false;  // the critic loss; MSE as in the reference
  int n_step = 1;
  rl::ReplayOptions replay = rl::kHighLevelReplay;
  rl::Schedule epsilon = rl::Schedule::linear(0.5, 0.01, 10'000);
  rl::Schedule param_noise = rl::Schedule::linear(0.2, 0.001, 10'000);  // sigma, normalised units
};

const PluginDescriptor& describe();

class PacPolicy : public Policy, public TargetPolicy {
 public:
  explicit PacPolicy(Options options) : options_(std::move(options)) {}

  void setup(const PolicySetup& setup) override;
  void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) override;
  void observe(const Transition& transition) override;
  UpdateStats update() override;
  bool learns() const override { return true; }
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;
  // pi^h_*: option argmax_k Q_*(s, k, x_*(s)), the parameters x_*(s) of every option, and that
  // maximum as the value.
  void target_decide(const nn::Matrix& observations, TargetDecisions& out) override;
  // State fields (rl/state_io.hpp): the nets and their targets, both Adams, "experience",
  // "rng/explore", "updates".
  void visit_state(rl::StateVisitor& v);

  // y = r + gamma^steps (1 - d) max_k Q_target(s', k, x_target(s')).
  void compute_targets(const rl::ReplayBatch& batch, nn::Matrix& targets);
  // One critic step: MSE (or Huber) of Q(s, k_taken, x_stored) against the targets.
  double critic_step(const rl::ReplayBatch& batch);
  // One actor step on L = -mean_batch sum_k Q(s, k, x_k(s)); the critic is not changed.
  double actor_step(const rl::ReplayBatch& batch);

  nn::Mlp& actor() { return *actor_; }
  nn::Mlp& critic() { return *critic_; }
  nn::Mlp& actor_target() { return *actor_target_; }
  nn::Mlp& critic_target() { return *critic_target_; }
  HybridCritic& hybrid() { return *hybrid_; }
  const ParameterSpace& space() const { return space_; }

 private:
  void require_setup(const char* call) const;
  // The actor's normalised parameters; kept in [-1, 1] for inverting gradients.
  nn::Var bounded_actor(nn::Mlp& actor, nn::Var s);

  Options options_;
  ParameterSpace space_;
  std::optional<nn::Mlp> actor_, critic_, actor_target_, critic_target_;
  std::optional<HybridCritic> hybrid_;
  std::unique_ptr<nn::Adam> actor_adam_, critic_adam_;
  std::optional<rl::Experience> experience_;
  rl::Rng explore_;
  std::int64_t updates_ = 0;

  // Scratch, reused so that steady-state acting and training do not allocate.
  nn::Tape act_tape_, target_tape_, critic_tape_, actor_tape_, decide_tape_;
  nn::Matrix act_input_, discount_, targets_, ascent_;
  std::vector<double> noisy_;
  std::vector<float> normalised_;
  rl::ReplayBatch batch_;
};

}  // namespace mthrl::pac
