#include "sac_learner.hpp"

#include <algorithm>
#include <cmath>

#include "mthrl/rl/net_keys.hpp"

namespace mthrl::sac {

namespace {

constexpr float kLogStdMin = -20.0f, kLogStdMax = 2.0f;

}  // namespace

nn::MlpSpec SacLearner::actor_spec(int observation_size, int action_size) const {
  // Mean and log-std of each action dimension.
  return rl::sized_network(options_.actor, observation_size, 2 * action_size,
                           nn::Activation::kIdentity);
}

void SacLearner::setup_more(const PolicySetup& setup) {
  target_entropy_ = options_.target_entropy.value_or(-static_cast<double>(action_size()));
  log_alpha_.value(0, 0) = static_cast<float>(std::log(options_.initial_alpha));
  alpha_adam_ =
      std::make_unique<nn::Adam>(nn::ParameterList<float>{&log_alpha_}, options_.alpha_adam);
  update_rng_ = rl::Rng(rl::derive_seed(setup.seed, "update"));
}

double SacLearner::alpha() const { return std::exp(static_cast<double>(log_alpha_.value(0, 0))); }

nn::Var SacLearner::sample_action(nn::Tape& tape, nn::Var z, rl::Rng& rng, nn::Var* log_prob) {
  const int n = action_size();
  const nn::Var out = actor().forward(z);
  const nn::Var mean = nn::slice_cols(out, 0, n);
  const nn::Var log_std = nn::clamp(nn::slice_cols(out, n, n), kLogStdMin, kLogStdMax);
  eps_.resize(out.rows(), n);
  for (Eigen::Index i = 0; i < eps_.size(); ++i) eps_.data()[i] = static_cast<float>(rng.normal());
  const nn::Var u = mean + nn::exp(log_std) * tape.input(eps_);
  *log_prob = nn::squashed_gaussian_log_prob(u, mean, log_std);
  return nn::tanh(u);
}

void SacLearner::act_unit(nn::Tape& tape, nn::Var observation, ActMode mode,
                          std::span<float> unit) {
  nn::Var a, log_prob;
  if (mode == ActMode::kExplore) {
    a = sample_action(tape, observation, explore_rng(), &log_prob);
  } else {
    a = nn::tanh(nn::slice_cols(actor().forward(observation), 0, action_size()));
  }
  std::copy(a.value().data(), a.value().data() + action_size(), unit.begin());
}

void SacLearner::next_actions(nn::Tape& tape, const nn::Matrix& next_observation,
                              nn::Matrix& next_action) {
  nn::Var log_prob;
  next_action = sample_action(tape, tape.input(next_observation), update_rng_, &log_prob).value();
  entropy_term_ = static_cast<float>(alpha()) * log_prob.value();
}

void SacLearner::target_actions(nn::Tape& tape, const nn::Matrix& observation, nn::Matrix& action) {
  action =
      nn::tanh(nn::slice_cols(actor().forward(tape.input(observation)), 0, action_size())).value();
}

void SacLearner::correct_next_value(nn::Matrix& next_value) { next_value -= entropy_term_; }

std::optional<double> SacLearner::improve_policy(const rl::TaggedBatch& batch) {
  const double loss = train_actor_and_alpha(batch);
  critics().sync_targets(options_.replay.target, critic_updates());
  return loss;
}

double SacLearner::train_actor_and_alpha(const rl::TaggedBatch& batch) {
  nn::Var log_prob;
  const double loss = actor_step(batch, [&](nn::Tape& tape, nn::Var z) {
    const nn::Var a = sample_action(tape, z, update_rng_, &log_prob);
    return nn::mean(static_cast<float>(alpha()) * log_prob - critics().q_min(z, a));
  });
  if (options_.auto_alpha) {
    // d/d log(alpha) of -log(alpha) mean(log pi + H_target), log pi held constant.
    entropy_gap_.resize(1, 1);
    entropy_gap_(0, 0) = static_cast<float>(log_prob.value().mean() + target_entropy_);
    alpha_tape_.clear();
    const nn::Var alpha_loss = -(alpha_tape_.param(log_alpha_) * alpha_tape_.input(entropy_gap_));
    alpha_adam_->zero_grad();
    alpha_tape_.backward(alpha_loss);
    alpha_adam_->step();
  }
  return loss;
}

void SacLearner::add_stats(std::vector<std::pair<std::string, double>>& values) const {
  values.emplace_back("alpha", alpha());
}

void SacLearner::visit_more(rl::StateVisitor& v) {
  v.matrix("log_alpha", log_alpha_.value);
  v.object("alpha_adam", *alpha_adam_);
  v.rng("rng/update", update_rng_);
}

}  // namespace mthrl::sac
