#include "mthrl/rl/critic_ensemble.hpp"

#include <stdexcept>

#include "mthrl/nn/grad_clip.hpp"
#include "mthrl/nn/ops.hpp"

namespace mthrl::rl {

CriticEnsemble::CriticEnsemble(int count, const nn::MlpSpec& spec, const nn::AdamOptions& adam,
                               Rng& init, double grad_clip)
    : grad_clip_(static_cast<float>(grad_clip)) {
  if (count < 1) throw std::invalid_argument("rl::CriticEnsemble: count must be >= 1");
  if (spec.widths.empty() || spec.widths.back() != 1) {
    throw std::invalid_argument("rl::CriticEnsemble: a critic has one output");
  }
  online_.reserve(count);  // the parameter lists below point into the nets
  for (int i = 0; i < count; ++i) online_.emplace_back(spec, init);
  target_ = online_;
  for (const nn::Mlp& net : online_) {
    parameters_.insert(parameters_.end(), net.parameters().begin(), net.parameters().end());
  }
  adam_ = std::make_unique<nn::Adam>(parameters_, adam);
}

void CriticEnsemble::target_min(nn::Tape& tape, const nn::Matrix& observation,
                                const nn::Matrix& action, nn::Matrix& out) {
  tape.clear();
  const nn::Var x = nn::concat_cols(tape.input(observation), tape.input(action));
  nn::Var q = target_[0].forward(x);
  for (int i = 1; i < count(); ++i) q = nn::minimum(q, target_[i].forward(x));
  out = q.value();
}

double CriticEnsemble::train(nn::Tape& tape, const nn::Matrix& observation,
                             const nn::Matrix& action, const nn::Matrix& target) {
  tape.clear();
  const nn::Var x = nn::concat_cols(tape.input(observation), tape.input(action));
  const nn::Var y = tape.input(target);
  nn::Var loss = nn::mse(online_[0].forward(x), y);
  for (int i = 1; i < count(); ++i) loss = loss + nn::mse(online_[i].forward(x), y);
  adam_->zero_grad();
  tape.backward(loss);
  if (grad_clip_ > 0) nn::clip_grad_norm(parameters_, grad_clip_);
  adam_->step();
  return loss.value()(0, 0);
}

nn::Var CriticEnsemble::q(int i, nn::Var observation, nn::Var action) {
  return online_.at(i).forward(nn::concat_cols(observation, action));
}

nn::Var CriticEnsemble::q_min(nn::Var observation, nn::Var action) {
  const nn::Var x = nn::concat_cols(observation, action);
  nn::Var q = online_[0].forward(x);
  for (int i = 1; i < count(); ++i) q = nn::minimum(q, online_[i].forward(x));
  return q;
}

void CriticEnsemble::set_frozen(bool frozen) {
  for (nn::Mlp& net : online_) net.set_frozen(frozen);
}

void CriticEnsemble::sync_targets(const TargetSync& sync, std::int64_t update) {
  for (int i = 0; i < count(); ++i) {
    sync.after_update(update, target_[i].parameters(), online_[i].parameters());
  }
}

void CriticEnsemble::visit_state(StateVisitor& v) {
  for (int i = 0; i < count(); ++i) {
    const std::string q = "q" + std::to_string(i);
    v.parameters(q, online_[i].parameters());
    v.parameters(q + "_target", target_[i].parameters());
  }
  v.object("adam", *adam_);
}

}  // namespace mthrl::rl
