#include "dqn_policy.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mthrl::dqn {

void DqnPolicy::setup(const PolicySetup& setup) {
  if (setup.options < 1) throw std::invalid_argument("dqn: needs discrete options (options >= 1)");
  if (setup.observation_size < 1) throw std::invalid_argument("dqn: empty observation");
  options_count_ = setup.options;
  rl::Rng init(rl::derive_seed(setup.seed, "init"));
  const QNetworkSpec spec{static_cast<int>(setup.observation_size), setup.options,
                          options_.q.widths, options_.q.hidden_activation, options_.dueling};
  q_.emplace(spec, init);
  q_target_.emplace(*q_);
  adam_ = std::make_unique<nn::Adam>(q_->parameters(), options_.adam);
  experience_.emplace(static_cast<int>(setup.observation_size), 0, options_.replay.buffer_size,
                      options_.n_step, options_.replay.gamma,
                      rl::derive_seed(setup.seed, "replay"));
  explore_ = rl::Rng(rl::derive_seed(setup.seed, "explore"));
  updates_ = 0;
}

void DqnPolicy::require_setup(const char* call) const {
  if (!q_) throw std::logic_error(fmt::format("dqn: {}() before setup()", call));
}

void DqnPolicy::act(std::span<const float> observation, ActMode mode, PolicyOutput& out) {
  require_setup("act");
  act_input_ = nn::ConstMatrixMap<float>(observation.data(), 1,
                                         static_cast<Eigen::Index>(observation.size()));
  act_tape_.clear();
  const nn::Var q = q_->forward(act_tape_.input(act_input_));
  out.q_values.assign(q.value().data(), q.value().data() + options_count_);
  const double epsilon =
      mode == ActMode::kExplore ? options_.epsilon.at(experience_->observed()) : 0.0;
  out.option = mode == ActMode::kExplore ? rl::epsilon_greedy(out.q_values, epsilon, explore_)
                                         : rl::argmax(out.q_values);
  out.params.clear();
  out.mean_params.clear();
  out.continuous.clear();
}

void DqnPolicy::target_decide(const nn::Matrix& observations, TargetDecisions& out) {
  require_setup("target_decide");
  decide_tape_.clear();
  const nn::Matrix& q = q_target_->forward(decide_tape_.input(observations)).value();
  const Eigen::Index rows = observations.rows();
  out.option.resize(static_cast<std::size_t>(rows));
  out.value.resize(rows, 1);
  out.params.resize(rows, 0);
  for (Eigen::Index r = 0; r < rows; ++r) {
    Eigen::Index best = 0;
    out.value(r, 0) = q.row(r).maxCoeff(&best);
    out.option[static_cast<std::size_t>(r)] = static_cast<int>(best);
  }
}

void DqnPolicy::observe(const Transition& t) {
  require_setup("observe");
  if (t.action.option < 0 || t.action.option >= options_count_) {
    throw std::invalid_argument(
        fmt::format("dqn: option {} outside 0..{}", t.action.option, options_count_ - 1));
  }
  experience_->add(t, {});
}

void DqnPolicy::compute_targets(const rl::ReplayBatch& batch, nn::Matrix& targets) {
  target_tape_.clear();
  const nn::Var next = target_tape_.input(batch.next_observation);
  const nn::Var q_next_target = q_target_->forward(next);
  if (options_.double_q) {
    nn::row_argmax<float>(q_->forward(next).value(), next_option_);  // online net selects
  } else {
    nn::row_argmax<float>(q_next_target.value(), next_option_);
  }
  batch.bootstrap_discount(options_.replay.gamma, discount_);
  targets.resize(batch.size(), 1);
  const auto values = q_next_target.value();
  for (int i = 0; i < batch.size(); ++i) {
    targets(i, 0) = batch.reward(i, 0) + discount_(i, 0) * values(i, next_option_(i));
  }
}

double DqnPolicy::train_on(const rl::ReplayBatch& batch) {
  compute_targets(batch, targets_);
  train_tape_.clear();
  const nn::Var q = q_->forward(train_tape_.input(batch.observation));
  const nn::Var taken = nn::gather(q, batch.option);
  const nn::Var y = train_tape_.input(targets_);
  const nn::Var loss = options_.loss == Loss::kHuber
                           ? nn::huber(taken, y, static_cast<float>(options_.huber_delta))
                           : nn::mse(taken, y);
  adam_->zero_grad();
  train_tape_.backward(loss);
  if (options_.grad_clip > 0) {
    nn::clip_grad_norm(q_->parameters(), static_cast<float>(options_.grad_clip));
  }
  adam_->step();
  ++updates_;
  options_.replay.target.after_update(updates_, q_target_->parameters(), q_->parameters());
  return loss.value()(0, 0);
}

UpdateStats DqnPolicy::update() {
  require_setup("update");
  UpdateStats stats;
  const int due = options_.replay.train.due(experience_->observed(), experience_->stored(),
                                            options_.replay.batch_size);
  if (due == 0) return stats;
  double loss = 0;
  for (int i = 0; i < due; ++i) {
    experience_->sample(options_.replay.batch_size, batch_);
    loss += train_on(batch_);
  }
  stats.updates = due;
  stats.values = {{"loss", loss / due},
                  {"epsilon", options_.epsilon.at(experience_->observed())},
                  {"lr", adam_->learning_rate()}};
  return stats;
}

void DqnPolicy::save_state(std::ostream& out) const {
  require_setup("save_state");
  rl::write_state(*this, out);
}

void DqnPolicy::load_state(std::istream& in) {
  require_setup("load_state");
  rl::read_state(*this, in, "dqn state");
}

void DqnPolicy::visit_state(rl::StateVisitor& v) {
  v.parameters("q", q_->parameters());
  v.parameters("q_target", q_target_->parameters());
  v.object("adam", *adam_);
  v.object("experience", *experience_);
  v.rng("rng/explore", explore_);
  v.integer("updates", updates_);
}

}  // namespace mthrl::dqn
