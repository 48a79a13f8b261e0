#include "td3_learner.hpp"

#include <algorithm>

#include "mthrl/rl/net_keys.hpp"
#include "mthrl/rl/noise.hpp"

namespace mthrl::td3 {

nn::MlpSpec Td3Learner::actor_spec(int observation_size, int action_size) const {
  return rl::sized_network(options_.actor, observation_size, action_size, nn::Activation::kTanh);
}

void Td3Learner::setup_more(const PolicySetup& setup) {
  actor_target_.emplace(actor());
  target_rng_ = rl::Rng(rl::derive_seed(setup.seed, "target_noise"));
  actor_updates_ = 0;
}

void Td3Learner::act_unit(nn::Tape&, nn::Var observation, ActMode mode, std::span<float> unit) {
  const nn::ConstMatrixMap<float> mu = actor().forward(observation).value();
  std::copy(mu.data(), mu.data() + action_size(), unit.begin());
  if (mode == ActMode::kExplore) {
    rl::add_gaussian(unit, options_.exploration_sigma, explore_rng());
    for (float& u : unit) u = std::clamp(u, -1.0f, 1.0f);
  }
}

void Td3Learner::next_actions(nn::Tape& tape, const nn::Matrix& next_observation,
                              nn::Matrix& next_action) {
  next_action = actor_target_->forward(tape.input(next_observation)).value();
  if (options_.ddpg) return;
  for (Eigen::Index i = 0; i < next_action.size(); ++i) {
    const double noise =
        rl::clipped_normal(target_rng_, options_.target_noise, options_.target_noise_clip);
    next_action.data()[i] =
        static_cast<float>(std::clamp(next_action.data()[i] + noise, -1.0, 1.0));
  }
}

void Td3Learner::target_actions(nn::Tape& tape, const nn::Matrix& observation, nn::Matrix& action) {
  action = actor_target_->forward(tape.input(observation)).value();
}

std::optional<double> Td3Learner::improve_policy(const rl::TaggedBatch& batch) {
  const int delay = options_.ddpg ? 1 : options_.policy_delay;
  if (critic_updates() % delay != 0) return std::nullopt;
  const double loss = train_actor(batch);
  // Targets follow in actor updates (README: target.* counts them).
  critics().sync_targets(options_.replay.target, actor_updates_);
  options_.replay.target.after_update(actor_updates_, actor_target_->parameters(),
                                      actor().parameters());
  return loss;
}

double Td3Learner::train_actor(const rl::TaggedBatch& batch) {
  ++actor_updates_;
  return actor_step(batch, [this](nn::Tape&, nn::Var z) {
    return -nn::mean(critics().q(0, z, actor().forward(z)));
  });
}

void Td3Learner::add_stats(std::vector<std::pair<std::string, double>>& values) const {
  values.emplace_back("critic_lr", critics().optimizer().learning_rate());
  values.emplace_back("actor_lr", actor_optimizer().learning_rate());
}

void Td3Learner::visit_more(rl::StateVisitor& v) {
  v.parameters("actor_target", actor_target_->parameters());
  v.rng("rng/target_noise", target_rng_);
  v.integer("actor_updates", actor_updates_);
}

}  // namespace mthrl::td3
