#pragma once
// One or more Q(s, a) critics with their target networks and one Adam over all of them: the
// single critic of DDPG and the twin critics of TD3 and SAC (clipped double Q-learning).
//
//   rl::CriticEnsemble critics(2, spec, adam_options, init_rng, clip); // spec: [obs+act, ..., 1]
//   critics.target_min(tape, z_next, a_next, q_next);              // min_i Q_i'(z', a'), B x 1
//   critics.train(tape, z, a, y);                                  // sum_i MSE(Q_i(z, a), y)
//   { nn::FrozenScope ... } -> critics.set_frozen(true); q = critics.q(0, z_var, a_var);
//   critics.sync_targets(sync, update);
//
// State fields (visit_state): "q<i>", "q<i>_target" (the parameters of critic i), "adam".

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/tape.hpp"
#include "mthrl/rl/state_io.hpp"
#include "mthrl/rl/target_sync.hpp"

namespace mthrl::rl {

class MTHRL_API CriticEnsemble {
 public:
  // Throws std::invalid_argument unless count >= 1 and the spec ends in one output. A positive
  // `grad_clip` clips the global gradient norm over all critics before each step.
  CriticEnsemble(int count, const nn::MlpSpec& spec, const nn::AdamOptions& adam, Rng& init,
                 double grad_clip = 0);
  CriticEnsemble(const CriticEnsemble&) = delete;  // the optimiser points at the nets
  CriticEnsemble& operator=(const CriticEnsemble&) = delete;

  int count() const { return static_cast<int>(online_.size()); }

  // min_i Q_i'(observation, action) of the target nets into `out` (B x 1), on `tape` (cleared
  // first; nothing needs a gradient).
  void target_min(nn::Tape& tape, const nn::Matrix& observation, const nn::Matrix& action,
                  nn::Matrix& out);
  // One Adam step on sum_i MSE(Q_i(observation, action), target); returns that loss.
  double train(nn::Tape& tape, const nn::Matrix& observation, const nn::Matrix& action,
               const nn::Matrix& target);

  // Q_i and min_i Q_i of the online nets on Vars of any tape, for actor losses (freeze first so
  // that only the actor receives gradients).
  nn::Var q(int i, nn::Var observation, nn::Var action);
  nn::Var q_min(nn::Var observation, nn::Var action);
  void set_frozen(bool frozen);

  // After gradient update number `update` (1, 2, ...): the targets follow as `sync` says.
  void sync_targets(const TargetSync& sync, std::int64_t update);

  nn::Mlp& online(int i) { return online_.at(i); }
  nn::Mlp& target(int i) { return target_.at(i); }
  const nn::Adam& optimizer() const { return *adam_; }

  void visit_state(StateVisitor& v);

 private:
  std::vector<nn::Mlp> online_;
  std::vector<nn::Mlp> target_;
  std::unique_ptr<nn::Adam> adam_;
  nn::ParameterList<float> parameters_;  // of every online critic
  float grad_clip_ = 0;
};

}  // namespace mthrl::rl
