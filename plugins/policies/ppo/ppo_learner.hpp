#pragma once
// PpoLearner: Gaussian PPO with GAE (Schulman et al. 2017), the flat baseline. Works in the unit
// action box [-1, 1]^n (rl::ActionScaling): the actor's mean ends in tanh, the log-std is one
// state-independent learned row, the critic is a separate net.
//
// Acting:  u ~ N(m(z), e^{2 l}) (explore) or u = m(z) (greedy); executed a = scale(clip(u, -1, 1)).
// observe: stores z, u, log pi_old(u|z), V(z), V(z'), r, terminated, truncated in a
//          rl::RolloutBuffer. u is the sampled (unclipped) value when the executed action is the
//          clipped sample; otherwise (another action was executed, e.g. after a safety
//          correction) it is the executed action mapped to the unit box.
// update:  when the rollout is full: GAE, then `epochs` passes over `minibatches` random
//          disjoint minibatches, each one Adam step on
//            L = -mean(min(rho A^, clip(rho, 1 +- eps) A^)) + c_v mean((V - R)^2) - c_e H
//          (A^: advantages normalised per minibatch, H the entropy of the Gaussian); then clear.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "mthrl/nn/nn.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/action_scaling.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/rollout_buffer.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::ppo {

struct PpoOptions {
  // Hidden widths and activations; input and output sizes are set in setup(). The actor's output
  // activation is tanh.
  nn::MlpSpec actor = {.widths = {256, 256}, .hidden_activation = nn::Activation::kLeakyRelu};
  nn::MlpSpec critic = {.widths = {256, 256}, .hidden_activation = nn::Activation::kLeakyRelu};
  nn::AdamOptions adam = {.lr = nn::LrSchedule::constant(4e-4)};
  double grad_clip = 10;  // global gradient norm; 0: none
  double log_std_init = -1;
  int rollout = 8192;
  int epochs = 32;
  int minibatches = 16;
  double clip_range = 0.2;
  double value_coef = 0.25;
  double entropy_coef = 0;
  double gamma = 0.95;
  double gae_lambda = 0.95;
  bool normalize_advantage = true;
};

// Losses of one minibatch step, before it.
struct PpoLosses {
  double policy = 0, value = 0, entropy = 0, total = 0;
};

class PpoLearner : public Policy {
 public:
  explicit PpoLearner(const PpoOptions& options) : options_(options) {}

  void setup(const PolicySetup& setup) override;
  void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) override;
  void observe(const Transition& transition) override;
  UpdateStats update() override;
  bool learns() const override { return true; }
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;
  // State fields (rl/state_io.hpp): the nets, "log_std", "adam", "rollout", both streams, the
  // counters and the pending explored sample.
  void visit_state(rl::StateVisitor& v);

  // One Adam step of L on a minibatch (public for tests and the benchmark).
  PpoLosses train_minibatch(const rl::RolloutBatch& batch);

  nn::Mlp& actor() { return *actor_; }
  nn::Mlp& critic() { return *critic_; }
  nn::Parameter& log_std() { return log_std_; }
  const rl::RolloutBuffer& rollout() const { return *rollout_; }

 private:
  PpoOptions options_;
  rl::ActionScaling scaling_;
  int action_size_ = 0;
  std::optional<nn::Mlp> actor_, critic_;
  nn::Parameter log_std_{"log_std", 1, 1};
  std::unique_ptr<nn::Adam> adam_;
  nn::ParameterList<float> parameters_;  // actor, critic, log-std: what Adam and the clip see
  std::unique_ptr<rl::RolloutBuffer> rollout_;
  rl::Rng explore_rng_, shuffle_rng_;
  std::int64_t observed_ = 0;
  std::int64_t updates_ = 0;
  std::vector<float> sample_;  // the last explored u, unclipped
  bool has_sample_ = false;    // act(kExplore) since the last observe()

  nn::Tape act_tape_, observe_tape_, train_tape_;
  nn::Matrix act_in_, observe_in_, stored_action_, advantage_;
  std::vector<float> unit_;
  std::vector<int> order_;
  rl::RolloutBatch batch_;
};

const PluginDescriptor& describe();

}  // namespace mthrl::ppo
