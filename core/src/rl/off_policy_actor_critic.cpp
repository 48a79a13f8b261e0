#include "mthrl/rl/off_policy_actor_critic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "mthrl/rl/net_keys.hpp"

namespace mthrl::rl {

OffPolicyActorCritic::OffPolicyActorCritic(const ActorCriticOptions& options, std::string name,
                                           int critics)
    : options_(options), name_(std::move(name)), critic_count_(critics) {}

void OffPolicyActorCritic::require_setup(const char* call) const {
  if (!actor_) throw std::logic_error(fmt::format("{}: {}() before setup()", name_, call));
}

void OffPolicyActorCritic::setup(const PolicySetup& setup) {
  if (setup.options != 0 || setup.continuous.size() == 0 || setup.observation_size == 0) {
    throw std::invalid_argument(name_ + ": needs observations and a continuous action, no options");
  }
  scaling_ = ActionScaling(setup.continuous);
  action_size_ = static_cast<int>(setup.continuous.size());
  const int obs = static_cast<int>(setup.observation_size);
  // The actor draws its initial weights first, then the critics: one stream, fixed order.
  Rng init(derive_seed(setup.seed, "init"));
  actor_.emplace(actor_spec(obs, action_size_), init);
  actor_adam_ = std::make_unique<nn::Adam>(actor_->parameters(), options_.actor_adam);
  critics_ = std::make_unique<CriticEnsemble>(
      critic_count_,
      sized_network(options_.critic, obs + action_size_, 1, nn::Activation::kIdentity),
      options_.critic_adam, init, options_.critic_grad_clip);
  replay_ = std::make_unique<TaggedReplay>(obs, action_size_, options_.replay.buffer_size);
  explore_rng_ = Rng(derive_seed(setup.seed, "explore"));
  replay_rng_ = Rng(derive_seed(setup.seed, "replay"));
  observed_ = critic_updates_ = 0;
  unit_.resize(action_size_);
  setup_more(setup);
}

void OffPolicyActorCritic::act(std::span<const float> observation, ActMode mode,
                               PolicyOutput& out) {
  require_setup("act");
  if (mode == ActMode::kExplore && observed_ < options_.replay.train.start) {
    for (float& u : unit_) u = static_cast<float>(explore_rng_.uniform(-1.0, 1.0));
  } else {
    act_in_ = Eigen::Map<const nn::Matrix>(observation.data(), 1,
                                           static_cast<Eigen::Index>(observation.size()));
    act_tape_.clear();
    act_unit(act_tape_, act_tape_.input(act_in_), mode, unit_);
  }
  scaling_.to_physical(unit_, out.continuous_only(action_size_));
}

void OffPolicyActorCritic::target_decide(const nn::Matrix& observations, TargetDecisions& out) {
  require_setup("target_decide");
  decide_tape_.clear();
  target_actions(decide_tape_, observations, decide_action_);
  critics_->target_min(decide_tape_, observations, decide_action_, out.value);
  const Eigen::Index rows = observations.rows();
  out.option.assign(static_cast<std::size_t>(rows), -1);
  out.params.resize(rows, action_size_);
  decide_physical_.resize(static_cast<std::size_t>(action_size_));
  for (Eigen::Index r = 0; r < rows; ++r) {
    scaling_.to_physical(std::span<const float>(decide_action_.row(r).data(), action_size_),
                         decide_physical_);
    for (int i = 0; i < action_size_; ++i)
      out.params(r, i) = static_cast<float>(decide_physical_[i]);
  }
}

void OffPolicyActorCritic::action_values(std::span<const float> observation,
                                         std::span<const double> actions,
                                         std::span<double> values) {
  require_setup("action_values");
  const auto n = static_cast<Eigen::Index>(values.size());
  if (actions.size() != values.size() * static_cast<std::size_t>(action_size_)) {
    throw std::invalid_argument(fmt::format("{}: action_values: {} values for {} actions of {}",
                                            name_, actions.size(), values.size(), action_size_));
  }
  const auto columns = static_cast<Eigen::Index>(observation.size());
  value_observation_ = nn::ConstMatrixMap<float>(observation.data(), 1, columns).replicate(n, 1);
  value_action_.resize(n, action_size_);
  for (Eigen::Index i = 0; i < n; ++i) {
    scaling_.to_unit(actions.subspan(static_cast<std::size_t>(i * action_size_),
                                     static_cast<std::size_t>(action_size_)),
                     std::span<float>(value_action_.row(i).data(), action_size_));
  }
  value_tape_.clear();
  const nn::Var q =
      critics_->q_min(value_tape_.input(value_observation_), value_tape_.input(value_action_));
  for (Eigen::Index i = 0; i < n; ++i) values[static_cast<std::size_t>(i)] = q.value()(i, 0);
}

void OffPolicyActorCritic::observe(const Transition& t) {
  require_setup("observe");
  scaling_.to_unit(t.action.continuous, unit_);
  replay_->add(t, unit_, observed_);
  ++observed_;
}

UpdateStats OffPolicyActorCritic::update() {
  require_setup("update");
  UpdateStats stats;
  const int due = options_.replay.train.due(observed_, replay_->size(), options_.replay.batch_size);
  double critic_loss = 0, actor_loss = 0;
  for (int i = 0; i < due; ++i) {
    const TaggedBatch& batch = sample_batch();
    compute_targets(batch, y_);
    critic_loss = train_critics(batch, y_);
    if (const std::optional<double> loss = improve_policy(batch)) actor_loss = *loss;
  }
  stats.updates = due;
  if (due > 0) {
    stats.values = {{"critic_loss", critic_loss}, {"actor_loss", actor_loss}};
    add_stats(stats.values);
  }
  return stats;
}

const TaggedBatch& OffPolicyActorCritic::sample_batch() {
  replay_->sample(options_.replay.batch_size, replay_rng_, batch_);
  return batch_;
}

void OffPolicyActorCritic::compute_targets(const TaggedBatch& batch, nn::Matrix& y) {
  const BootstrapBatch view{batch.sequence, batch.rows.reward, batch.rows.terminated,
                            batch.rows.steps};
  next_obs_ = batch.rows.next_observation;
  if (hook_.rewrite_next_observation) hook_.rewrite_next_observation(view, next_obs_);
  target_tape_.clear();
  next_actions(target_tape_, next_obs_, next_action_);
  critics_->target_min(target_tape_, next_obs_, next_action_, next_value_);
  correct_next_value(next_value_);
  if (hook_.rewrite_next_value) hook_.rewrite_next_value(view, next_obs_, next_value_);
  batch.rows.bootstrap_discount(options_.replay.gamma, discount_);
  y = batch.rows.reward + discount_.cwiseProduct(next_value_);
}

void OffPolicyActorCritic::correct_next_value(nn::Matrix&) {}

void OffPolicyActorCritic::add_stats(std::vector<std::pair<std::string, double>>&) const {}

double OffPolicyActorCritic::train_critics(const TaggedBatch& batch, const nn::Matrix& y) {
  ++critic_updates_;
  return critics_->train(critic_tape_, batch.rows.observation, batch.action, y);
}

double OffPolicyActorCritic::actor_step(
    const TaggedBatch& batch, const std::function<nn::Var(nn::Tape& tape, nn::Var z)>& loss_of) {
  // Frozen critics pass the gradient through to the actor without collecting their own.
  critics_->set_frozen(true);
  actor_tape_.clear();
  const nn::Var loss = loss_of(actor_tape_, actor_tape_.input(batch.rows.observation));
  actor_adam_->zero_grad();
  actor_tape_.backward(loss);
  if (options_.actor_grad_clip > 0) {
    nn::clip_grad_norm(actor_->parameters(), static_cast<float>(options_.actor_grad_clip));
  }
  actor_adam_->step();
  critics_->set_frozen(false);
  return loss.value()(0, 0);
}

void OffPolicyActorCritic::save_state(std::ostream& out) const {
  require_setup("save_state");
  write_state(*this, out);
}

void OffPolicyActorCritic::load_state(std::istream& in) {
  require_setup("load_state");
  read_state(*this, in, name_ + " state");
}

void OffPolicyActorCritic::visit_state(StateVisitor& v) {
  v.parameters("actor", actor_->parameters());
  v.object("actor_adam", *actor_adam_);
  v.object("critics", *critics_);
  v.object("replay", *replay_);
  v.rng("rng/explore", explore_rng_);
  v.rng("rng/replay", replay_rng_);
  v.integer("observed", observed_);
  v.integer("critic_updates", critic_updates_);
  visit_more(v);
}

}  // namespace mthrl::rl
