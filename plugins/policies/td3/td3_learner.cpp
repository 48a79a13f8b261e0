#include "td3_learner.hpp"

#include <algorithm>
#include <stdexcept>

#include "mthrl/rl/noise.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::td3 {

void Td3Learner::setup(const PolicySetup& setup) {
  if (setup.options != 0 || setup.continuous.size() == 0 || setup.observation_size == 0) {
    throw std::invalid_argument("td3: needs observations and a continuous action, no options");
  }
  scaling_ = rl::ActionScaling(setup.continuous);
  action_size_ = static_cast<int>(setup.continuous.size());
  const int obs = static_cast<int>(setup.observation_size);
  std::mt19937_64 init(rl::derive_seed(setup.seed, "init"));
  actor_.emplace(rl::sized_network(options_.actor, obs, action_size_, nn::Activation::kTanh), init);
  actor_target_.emplace(*actor_);
  actor_adam_ = std::make_unique<nn::Adam>(actor_->parameters(), options_.actor_adam);
  critics_ = std::make_unique<rl::CriticEnsemble>(
      options_.ddpg ? 1 : 2,
      rl::sized_network(options_.critic, obs + action_size_, 1, nn::Activation::kIdentity),
      options_.critic_adam, init, options_.critic_grad_clip);
  replay_ = std::make_unique<rl::TaggedReplay>(obs, action_size_, options_.buffer_capacity);
  explore_rng_ = rl::Rng(rl::derive_seed(setup.seed, "explore"));
  replay_rng_ = rl::Rng(rl::derive_seed(setup.seed, "replay"));
  target_rng_ = rl::Rng(rl::derive_seed(setup.seed, "target_noise"));
  observed_ = critic_updates_ = actor_updates_ = 0;
  unit_.resize(action_size_);
}

void Td3Learner::act(std::span<const float> observation, ActMode mode, PolicyOutput& out) {
  if (!actor_) throw std::logic_error("td3: act() before setup()");
  if (mode == ActMode::kExplore && observed_ < options_.cadence.start) {
    for (float& u : unit_) u = static_cast<float>(explore_rng_.uniform(-1.0, 1.0));
  } else {
    act_in_ = Eigen::Map<const nn::Matrix>(observation.data(), 1,
                                           static_cast<Eigen::Index>(observation.size()));
    act_tape_.clear();
    const nn::ConstMatrixMap<float> mu = actor_->forward(act_tape_.input(act_in_)).value();
    std::copy(mu.data(), mu.data() + action_size_, unit_.begin());
    if (mode == ActMode::kExplore) {
      rl::add_gaussian(unit_, options_.exploration_sigma, explore_rng_);
      for (float& u : unit_) u = std::clamp(u, -1.0f, 1.0f);
    }
  }
  scaling_.to_physical(unit_, out.continuous_only(action_size_));
}

void Td3Learner::observe(const Transition& t) {
  if (!replay_) throw std::logic_error("td3: observe() before setup()");
  scaling_.to_unit(t.action.continuous, unit_);
  replay_->add(t, unit_, observed_);
  ++observed_;
}

UpdateStats Td3Learner::update() {
  UpdateStats stats;
  const int due = options_.cadence.due(observed_, replay_->size(), options_.batch_size);
  double critic_loss = 0, actor_loss = 0;
  for (int i = 0; i < due; ++i) {
    const rl::TaggedBatch& batch = sample_batch();
    compute_targets(batch, y_);
    critic_loss = train_critics(batch, y_);
    const int delay = options_.ddpg ? 1 : options_.policy_delay;
    if (critic_updates_ % delay == 0) {
      actor_loss = train_actor(batch);
      critics_->sync_targets(options_.target, actor_updates_);
      options_.target.after_update(actor_updates_, actor_target_->parameters(),
                                   actor_->parameters());
    }
  }
  stats.updates = due;
  if (due > 0) {
    stats.values = {{"critic_loss", critic_loss},
                    {"actor_loss", actor_loss},
                    {"critic_lr", critics_->optimizer().learning_rate()},
                    {"actor_lr", actor_adam_->learning_rate()}};
  }
  return stats;
}

const rl::TaggedBatch& Td3Learner::sample_batch() {
  replay_->sample(options_.batch_size, replay_rng_, batch_);
  return batch_;
}

void Td3Learner::compute_targets(const rl::TaggedBatch& batch, nn::Matrix& y) {
  const rl::BootstrapBatch view{batch.sequence, batch.rows.reward, batch.rows.terminated,
                                batch.rows.steps};
  next_obs_ = batch.rows.next_observation;
  if (hook_.rewrite_next_observation) hook_.rewrite_next_observation(view, next_obs_);
  target_tape_.clear();
  next_action_ = actor_target_->forward(target_tape_.input(next_obs_)).value();
  if (!options_.ddpg) {
    for (Eigen::Index i = 0; i < next_action_.size(); ++i) {
      const double noise =
          rl::clipped_normal(target_rng_, options_.target_noise, options_.target_noise_clip);
      next_action_.data()[i] =
          static_cast<float>(std::clamp(next_action_.data()[i] + noise, -1.0, 1.0));
    }
  }
  critics_->target_min(target_tape_, next_obs_, next_action_, next_value_);
  if (hook_.rewrite_next_value) hook_.rewrite_next_value(view, next_obs_, next_value_);
  batch.rows.bootstrap_discount(options_.gamma, discount_);
  y = batch.rows.reward + discount_.cwiseProduct(next_value_);
}

double Td3Learner::train_critics(const rl::TaggedBatch& batch, const nn::Matrix& y) {
  ++critic_updates_;
  return critics_->train(critic_tape_, batch.rows.observation, batch.action, y);
}

double Td3Learner::train_actor(const rl::TaggedBatch& batch) {
  ++actor_updates_;
  critics_->set_frozen(true);
  actor_tape_.clear();
  const nn::Var z = actor_tape_.input(batch.rows.observation);
  const nn::Var loss = -nn::mean(critics_->q(0, z, actor_->forward(z)));
  actor_adam_->zero_grad();
  actor_tape_.backward(loss);
  if (options_.actor_grad_clip > 0) {
    nn::clip_grad_norm(actor_->parameters(), static_cast<float>(options_.actor_grad_clip));
  }
  actor_adam_->step();
  critics_->set_frozen(false);
  return loss.value()(0, 0);
}

void Td3Learner::save_state(std::ostream& out) const {
  if (!actor_) throw std::logic_error("td3: save_state() before setup()");
  rl::StateWriter w;
  w.archive().add_parameters("actor", actor_->parameters());
  w.archive().add_parameters("actor_target", actor_target_->parameters());
  actor_adam_->save_state(w.archive(), "actor_adam");
  critics_->save_state(w, "critics");
  replay_->save_state(w, "replay");
  w.add_rng("rng/explore", explore_rng_);
  w.add_rng("rng/replay", replay_rng_);
  w.add_rng("rng/target_noise", target_rng_);
  w.add_int("observed", observed_);
  w.add_int("critic_updates", critic_updates_);
  w.add_int("actor_updates", actor_updates_);
  w.write(out);
}

void Td3Learner::load_state(std::istream& in) {
  if (!actor_) throw std::logic_error("td3: load_state() before setup()");
  const rl::StateReader r = rl::StateReader::read(in, "td3 state");
  r.archive().load_parameters("actor", actor_->parameters());
  r.archive().load_parameters("actor_target", actor_target_->parameters());
  actor_adam_->load_state(r.archive(), "actor_adam");
  critics_->load_state(r, "critics");
  replay_->load_state(r, "replay");
  r.read_rng("rng/explore", explore_rng_);
  r.read_rng("rng/replay", replay_rng_);
  r.read_rng("rng/target_noise", target_rng_);
  observed_ = r.read_int("observed");
  critic_updates_ = r.read_int("critic_updates");
  actor_updates_ = r.read_int("actor_updates");
}

}  // namespace mthrl::td3
