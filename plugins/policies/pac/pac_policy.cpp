#include "pac_policy.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "inverting_gradients.hpp"

namespace mthrl::pac {

namespace {}  // namespace

void PacPolicy::setup(const PolicySetup& setup) {
  if (setup.options < 1 || setup.option_params.size() != static_cast<std::size_t>(setup.options)) {
    throw std::invalid_argument("pac: needs options >= 1 with the parameter bounds of each");
  }
  if (setup.observation_size < 1) throw std::invalid_argument("pac: empty observation");
  space_ = ParameterSpace(setup.option_params);
  if (space_.size() < 1) throw std::invalid_argument("pac: no option has a parameter");
  const int obs = static_cast<int>(setup.observation_size);
  const nn::Activation out =
      options_.bounds == BoundMode::kTanh ? nn::Activation::kTanh : nn::Activation::kIdentity;
  rl::Rng init(rl::derive_seed(setup.seed, "init"));
  actor_.emplace(rl::sized_network(options_.actor, obs, space_.size(), out), init);
  critic_.emplace(rl::sized_network(options_.critic, obs + space_.size(), setup.options,
                                    nn::Activation::kIdentity),
                  init);
  actor_target_.emplace(*actor_);
  critic_target_.emplace(*critic_);
  hybrid_.emplace(space_, options_.multi_pass);
  actor_adam_ = std::make_unique<nn::Adam>(actor_->parameters(), options_.actor_adam);
  critic_adam_ = std::make_unique<nn::Adam>(critic_->parameters(), options_.critic_adam);
  experience_.emplace(obs, space_.size(), options_.replay.buffer_size, options_.n_step,
                      options_.replay.gamma, rl::derive_seed(setup.seed, "replay"));
  explore_ = rl::Rng(rl::derive_seed(setup.seed, "explore"));
  updates_ = 0;
  normalised_.assign(space_.size(), 0.0f);
}

void PacPolicy::require_setup(const char* call) const {
  if (!actor_) throw std::logic_error(fmt::format("pac: {}() before setup()", call));
}

nn::Var PacPolicy::bounded_actor(nn::Mlp& actor, nn::Var s) {
  const nn::Var x = actor.forward(s);
  return options_.bounds == BoundMode::kTanh ? x : nn::clamp(x, -1.0f, 1.0f);
}

void PacPolicy::act(std::span<const float> observation, ActMode mode, PolicyOutput& out) {
  require_setup("act");
  act_input_ = nn::ConstMatrixMap<float>(observation.data(), 1,
                                         static_cast<Eigen::Index>(observation.size()));
  act_tape_.clear();
  const nn::Var s = act_tape_.input(act_input_);
  const nn::Var x = bounded_actor(*actor_, s);
  const nn::Var q = hybrid_->q_values(*critic_, s, x);
  out.q_values.assign(q.value().data(), q.value().data() + space_.options());
  noisy_.assign(x.value().data(), x.value().data() + space_.size());
  if (mode == ActMode::kExplore) {
    const std::int64_t t = experience_->observed();
    out.option = rl::epsilon_greedy(out.q_values, options_.epsilon.at(t), explore_);
    rl::add_gaussian(noisy_, options_.param_noise.at(t), explore_);
    rl::clip(noisy_, -1.0, 1.0);
  } else {
    out.option = rl::argmax(out.q_values);
  }
  normalised_.assign(noisy_.begin(), noisy_.end());
  space_.to_physical(normalised_, out.params);
  space_.to_physical(std::span<const float>(x.value().data(), space_.size()), out.mean_params);
  out.continuous.clear();
}

void PacPolicy::target_decide(const nn::Matrix& observations, TargetDecisions& out) {
  require_setup("target_decide");
  decide_tape_.clear();
  const nn::Var s = decide_tape_.input(observations);
  const nn::Var x = bounded_actor(*actor_target_, s);
  const nn::Matrix& q = hybrid_->q_values(*critic_target_, s, x).value();
  const Eigen::Index rows = observations.rows();
  out.option.resize(static_cast<std::size_t>(rows));
  out.value.resize(rows, 1);
  out.params.resize(rows, space_.size());
  for (Eigen::Index r = 0; r < rows; ++r) {
    Eigen::Index best = 0;
    out.value(r, 0) = q.row(r).maxCoeff(&best);
    out.option[static_cast<std::size_t>(r)] = static_cast<int>(best);
    space_.to_physical(std::span<const float>(x.value().row(r).data(), space_.size()), noisy_);
    for (int i = 0; i < space_.size(); ++i) out.params(r, i) = static_cast<float>(noisy_[i]);
  }
}

void PacPolicy::observe(const Transition& t) {
  require_setup("observe");
  if (t.action.option < 0 || t.action.option >= space_.options()) {
    throw std::invalid_argument(
        fmt::format("pac: option {} outside 0..{}", t.action.option, space_.options() - 1));
  }
  space_.to_normalised(t.action.params, normalised_);
  experience_->add(t, normalised_);
}

void PacPolicy::compute_targets(const rl::ReplayBatch& batch, nn::Matrix& targets) {
  target_tape_.clear();
  const nn::Var next = target_tape_.input(batch.next_observation);
  const nn::Var q_next =
      hybrid_->q_values(*critic_target_, next, bounded_actor(*actor_target_, next));
  batch.bootstrap_discount(options_.replay.gamma, discount_);
  targets = batch.reward + discount_.cwiseProduct(q_next.value().rowwise().maxCoeff());
}

double PacPolicy::critic_step(const rl::ReplayBatch& batch) {
  compute_targets(batch, targets_);
  critic_tape_.clear();
  const nn::Var q = hybrid_->q_values(*critic_, critic_tape_.input(batch.observation),
                                      critic_tape_.input(batch.action));
  const nn::Var taken = nn::gather(q, batch.option);
  const nn::Var y = critic_tape_.input(targets_);
  const nn::Var loss = options_.huber ? nn::huber(taken, y) : nn::mse(taken, y);
  critic_adam_->zero_grad();
  critic_tape_.backward(loss);
  if (options_.critic_grad_clip > 0) {
    nn::clip_grad_norm(critic_->parameters(), static_cast<float>(options_.critic_grad_clip));
  }
  critic_adam_->step();
  return loss.value()(0, 0);
}

double PacPolicy::actor_step(const rl::ReplayBatch& batch) {
  actor_tape_.clear();
  const nn::Var s = actor_tape_.input(batch.observation);
  const nn::Var x = actor_->forward(s);
  // dQ/dx at the actor's output, through the frozen critic; then back into the actor only.
  const nn::Var x_leaf = actor_tape_.variable(x.value());
  nn::Var loss;
  {
    nn::FrozenScope frozen(*critic_);
    const nn::Var q = hybrid_->q_values(*critic_, s, x_leaf);
    loss = -(nn::sum(q) * (1.0f / static_cast<float>(batch.size())));
    actor_tape_.backward(loss);
  }
  ascent_ = -x_leaf.grad();
  if (options_.bounds == BoundMode::kInvertingGradients) {
    invert_gradients(ascent_, x.value(), -1.0f, 1.0f);
  }
  ascent_ *= -1.0f;  // the seed is the gradient of the loss, i.e. minus the ascent
  actor_adam_->zero_grad();
  actor_tape_.backward(x, ascent_);
  if (options_.actor_grad_clip > 0) {
    nn::clip_grad_norm(actor_->parameters(), static_cast<float>(options_.actor_grad_clip));
  }
  actor_adam_->step();
  return loss.value()(0, 0);
}

UpdateStats PacPolicy::update() {
  require_setup("update");
  UpdateStats stats;
  const int due = options_.replay.train.due(experience_->observed(), experience_->stored(),
                                            options_.replay.batch_size);
  if (due == 0) return stats;
  double critic_loss = 0, actor_loss = 0;
  for (int i = 0; i < due; ++i) {
    experience_->sample(options_.replay.batch_size, batch_);
    critic_loss += critic_step(batch_);
    actor_loss += actor_step(batch_);
    ++updates_;
    options_.replay.target.after_update(updates_, critic_target_->parameters(),
                                        critic_->parameters());
    options_.replay.target.after_update(updates_, actor_target_->parameters(),
                                        actor_->parameters());
  }
  const std::int64_t t = experience_->observed();
  stats.updates = due;
  stats.values = {{"critic_loss", critic_loss / due},
                  {"actor_loss", actor_loss / due},
                  {"epsilon", options_.epsilon.at(t)},
                  {"param_noise", options_.param_noise.at(t)}};
  return stats;
}

void PacPolicy::save_state(std::ostream& out) const {
  require_setup("save_state");
  rl::write_state(*this, out);
}

void PacPolicy::load_state(std::istream& in) {
  require_setup("load_state");
  rl::read_state(*this, in, "pac state");
}

void PacPolicy::visit_state(rl::StateVisitor& v) {
  v.parameters("actor", actor_->parameters());
  v.parameters("critic", critic_->parameters());
  v.parameters("actor_target", actor_target_->parameters());
  v.parameters("critic_target", critic_target_->parameters());
  v.object("actor_adam", *actor_adam_);
  v.object("critic_adam", *critic_adam_);
  v.object("experience", *experience_);
  v.rng("rng/explore", explore_);
  v.integer("updates", updates_);
}

}  // namespace mthrl::pac
