#pragma once
// DqnPolicy: Double DQN (van Hasselt et al. 2016) over discrete options, optionally with a
// dueling head. See README.md for the equations and keys.

#include <memory>
#include <optional>

#include "mthrl/nn/nn.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/rl.hpp"
#include "mthrl/target_policy.hpp"
#include "q_network.hpp"

namespace mthrl::dqn {

enum class Loss { kHuber, kMse };

struct Options {
  // Hidden widths and activation of the Q network; its sizes are set in setup().
  nn::MlpSpec q = {.widths = {256, 256}, .hidden_activation = nn::Activation::kRelu};
  bool dueling = false;
  nn::AdamOptions adam = {.lr = nn::LrSchedule::constant(1e-4)};
  double grad_clip = 10;  // global norm; 0: none
  int n_step = 1;
  bool double_q = true;
  Loss loss = Loss::kHuber;
  double huber_delta = 1;
  rl::ReplayOptions replay = rl::kHighLevelReplay;
  rl::Schedule epsilon = rl::Schedule::linear(1.0, 0.05, 10'000);
};

const PluginDescriptor& describe();

class DqnPolicy : public Policy, public TargetPolicy {
 public:
  explicit DqnPolicy(Options options) : options_(std::move(options)) {}

  void setup(const PolicySetup& setup) override;
  void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) override;
  void observe(const Transition& transition) override;
  UpdateStats update() override;
  bool learns() const override { return true; }
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;
  // The target network's greedy option argmax_k Q_target(s, k) and its value.
  void target_decide(const nn::Matrix& observations, TargetDecisions& out) override;
  // State fields (rl/state_io.hpp): "q", "q_target", "adam", "experience", "rng/explore",
  // "updates".
  void visit_state(rl::StateVisitor& v);

  // y = r + gamma^steps (1 - d) Q_target(s', argmax_k Q(s', k))   (double_q; else max_k Q_target)
  void compute_targets(const rl::ReplayBatch& batch, nn::Matrix& targets);
  // One gradient step on a batch; returns the loss.
  double train_on(const rl::ReplayBatch& batch);

  QNetwork& q() { return *q_; }
  QNetwork& q_target() { return *q_target_; }
  const Options& options() const { return options_; }

 private:
  void require_setup(const char* call) const;

  Options options_;
  int options_count_ = 0;
  std::optional<QNetwork> q_, q_target_;
  std::unique_ptr<nn::Adam> adam_;
  std::optional<rl::Experience> experience_;
  rl::Rng explore_;
  std::int64_t updates_ = 0;

  // Scratch, kept across calls so that steady-state acting and training do not allocate.
  nn::Tape act_tape_, target_tape_, train_tape_, decide_tape_;
  nn::Matrix act_input_, next_value_, discount_, targets_;
  nn::Indices next_option_;
  rl::ReplayBatch batch_;
};

}  // namespace mthrl::dqn
