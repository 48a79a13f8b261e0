#include "sac_learner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mthrl/rl/state_io.hpp"

namespace mthrl::sac {

namespace {

constexpr float kLogStdMin = -20.0f, kLogStdMax = 2.0f;

}  // namespace

void SacLearner::setup(const PolicySetup& setup) {
  if (setup.options != 0 || setup.continuous.size() == 0 || setup.observation_size == 0) {
    throw std::invalid_argument("sac: needs observations and a continuous action, no options");
  }
  scaling_ = rl::ActionScaling(setup.continuous);
  action_size_ = static_cast<int>(setup.continuous.size());
  target_entropy_ = options_.target_entropy.value_or(-static_cast<double>(action_size_));
  const int obs = static_cast<int>(setup.observation_size);
  std::mt19937_64 init(rl::derive_seed(setup.seed, "init"));
  actor_.emplace(
      rl::sized_network(options_.actor, obs, 2 * action_size_, nn::Activation::kIdentity), init);
  actor_adam_ = std::make_unique<nn::Adam>(actor_->parameters(), options_.actor_adam);
  critics_ = std::make_unique<rl::CriticEnsemble>(
      2, rl::sized_network(options_.critic, obs + action_size_, 1, nn::Activation::kIdentity),
      options_.critic_adam, init, options_.critic_grad_clip);
  log_alpha_.value(0, 0) = static_cast<float>(std::log(options_.initial_alpha));
  alpha_adam_ =
      std::make_unique<nn::Adam>(nn::ParameterList<float>{&log_alpha_}, options_.alpha_adam);
  replay_ = std::make_unique<rl::TaggedReplay>(obs, action_size_, options_.buffer_capacity);
  explore_rng_ = rl::Rng(rl::derive_seed(setup.seed, "explore"));
  replay_rng_ = rl::Rng(rl::derive_seed(setup.seed, "replay"));
  update_rng_ = rl::Rng(rl::derive_seed(setup.seed, "update"));
  observed_ = updates_ = 0;
  unit_.resize(action_size_);
}

double SacLearner::alpha() const { return std::exp(static_cast<double>(log_alpha_.value(0, 0))); }

nn::Var SacLearner::sample_action(nn::Tape& tape, nn::Var z, rl::Rng& rng, nn::Var* log_prob) {
  const nn::Var out = actor_->forward(z);
  const nn::Var mean = nn::slice_cols(out, 0, action_size_);
  const nn::Var log_std =
      nn::clamp(nn::slice_cols(out, action_size_, action_size_), kLogStdMin, kLogStdMax);
  eps_.resize(out.rows(), action_size_);
  for (Eigen::Index i = 0; i < eps_.size(); ++i) eps_.data()[i] = static_cast<float>(rng.normal());
  const nn::Var u = mean + nn::exp(log_std) * tape.input(eps_);
  *log_prob = nn::squashed_gaussian_log_prob(u, mean, log_std);
  return nn::tanh(u);
}

void SacLearner::act(std::span<const float> observation, ActMode mode, PolicyOutput& out) {
  if (!actor_) throw std::logic_error("sac: act() before setup()");
  if (mode == ActMode::kExplore && observed_ < options_.cadence.start) {
    for (float& u : unit_) u = static_cast<float>(explore_rng_.uniform(-1.0, 1.0));
  } else {
    act_in_ = Eigen::Map<const nn::Matrix>(observation.data(), 1,
                                           static_cast<Eigen::Index>(observation.size()));
    act_tape_.clear();
    const nn::Var z = act_tape_.input(act_in_);
    nn::Var a, log_prob;
    if (mode == ActMode::kExplore) {
      a = sample_action(act_tape_, z, explore_rng_, &log_prob);
    } else {
      a = nn::tanh(nn::slice_cols(actor_->forward(z), 0, action_size_));
    }
    std::copy(a.value().data(), a.value().data() + action_size_, unit_.begin());
  }
  scaling_.to_physical(unit_, out.continuous_only(action_size_));
}

void SacLearner::observe(const Transition& t) {
  if (!replay_) throw std::logic_error("sac: observe() before setup()");
  scaling_.to_unit(t.action.continuous, unit_);
  replay_->add(t, unit_, observed_);
  ++observed_;
}

UpdateStats SacLearner::update() {
  UpdateStats stats;
  const int due = options_.cadence.due(observed_, replay_->size(), options_.batch_size);
  double critic_loss = 0, actor_loss = 0;
  for (int i = 0; i < due; ++i) {
    const rl::TaggedBatch& batch = sample_batch();
    compute_targets(batch, y_);
    critic_loss = train_critics(batch, y_);
    actor_loss = train_actor_and_alpha(batch);
    critics_->sync_targets(options_.target, updates_);
  }
  stats.updates = due;
  if (due > 0) {
    stats.values = {{"critic_loss", critic_loss}, {"actor_loss", actor_loss}, {"alpha", alpha()}};
  }
  return stats;
}

const rl::TaggedBatch& SacLearner::sample_batch() {
  replay_->sample(options_.batch_size, replay_rng_, batch_);
  return batch_;
}

void SacLearner::compute_targets(const rl::TaggedBatch& batch, nn::Matrix& y) {
  const rl::BootstrapBatch view{batch.sequence, batch.rows.reward, batch.rows.terminated,
                                batch.rows.steps};
  next_obs_ = batch.rows.next_observation;
  if (hook_.rewrite_next_observation) hook_.rewrite_next_observation(view, next_obs_);
  target_tape_.clear();
  nn::Var log_prob;
  next_action_ =
      sample_action(target_tape_, target_tape_.input(next_obs_), update_rng_, &log_prob).value();
  const nn::Matrix entropy_term = static_cast<float>(alpha()) * log_prob.value();
  critics_->target_min(target_tape_, next_obs_, next_action_, next_value_);
  next_value_ -= entropy_term;
  if (hook_.rewrite_next_value) hook_.rewrite_next_value(view, next_obs_, next_value_);
  batch.rows.bootstrap_discount(options_.gamma, discount_);
  y = batch.rows.reward + discount_.cwiseProduct(next_value_);
}

double SacLearner::train_critics(const rl::TaggedBatch& batch, const nn::Matrix& y) {
  ++updates_;
  return critics_->train(critic_tape_, batch.rows.observation, batch.action, y);
}

double SacLearner::train_actor_and_alpha(const rl::TaggedBatch& batch) {
  critics_->set_frozen(true);
  actor_tape_.clear();
  const nn::Var z = actor_tape_.input(batch.rows.observation);
  nn::Var log_prob;
  const nn::Var a = sample_action(actor_tape_, z, update_rng_, &log_prob);
  const nn::Var loss = nn::mean(static_cast<float>(alpha()) * log_prob - critics_->q_min(z, a));
  actor_adam_->zero_grad();
  actor_tape_.backward(loss);
  if (options_.actor_grad_clip > 0) {
    nn::clip_grad_norm(actor_->parameters(), static_cast<float>(options_.actor_grad_clip));
  }
  actor_adam_->step();
  critics_->set_frozen(false);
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
  return loss.value()(0, 0);
}

void SacLearner::save_state(std::ostream& out) const {
  if (!actor_) throw std::logic_error("sac: save_state() before setup()");
  rl::StateWriter w;
  w.archive().add_parameters("actor", actor_->parameters());
  actor_adam_->save_state(w.archive(), "actor_adam");
  critics_->save_state(w, "critics");
  w.archive().add_matrix<float>("log_alpha", log_alpha_.value);
  alpha_adam_->save_state(w.archive(), "alpha_adam");
  replay_->save_state(w, "replay");
  w.add_rng("rng/explore", explore_rng_);
  w.add_rng("rng/replay", replay_rng_);
  w.add_rng("rng/update", update_rng_);
  w.add_int("observed", observed_);
  w.add_int("updates", updates_);
  w.write(out);
}

void SacLearner::load_state(std::istream& in) {
  if (!actor_) throw std::logic_error("sac: load_state() before setup()");
  const rl::StateReader r = rl::StateReader::read(in, "sac state");
  r.archive().load_parameters("actor", actor_->parameters());
  actor_adam_->load_state(r.archive(), "actor_adam");
  critics_->load_state(r, "critics");
  r.archive().read_matrix("log_alpha", log_alpha_.value);
  alpha_adam_->load_state(r.archive(), "alpha_adam");
  replay_->load_state(r, "replay");
  r.read_rng("rng/explore", explore_rng_);
  r.read_rng("rng/replay", replay_rng_);
  r.read_rng("rng/update", update_rng_);
  observed_ = r.read_int("observed");
  updates_ = r.read_int("updates");
}

}  // namespace mthrl::sac
