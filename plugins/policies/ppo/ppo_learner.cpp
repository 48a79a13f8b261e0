#include "ppo_learner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mthrl/rl/net_keys.hpp"
#include "ppo_loss.hpp"

namespace mthrl::ppo {

namespace {

// Tolerance of "the executed action is the clipped sample" after the round trip through
// physical units.
constexpr float kSameAction = 1e-5f;

}  // namespace

void PpoLearner::setup(const PolicySetup& setup) {
  if (setup.options != 0 || setup.continuous.size() == 0 || setup.observation_size == 0) {
    throw std::invalid_argument("ppo: needs observations and a continuous action, no options");
  }
  if (options_.rollout < 1 || options_.minibatches < 1 || options_.epochs < 1 ||
      options_.minibatches > options_.rollout) {
    throw std::invalid_argument("ppo: needs 1 <= minibatches <= rollout and epochs >= 1");
  }
  scaling_ = rl::ActionScaling(setup.continuous);
  action_size_ = static_cast<int>(setup.continuous.size());
  const int obs = static_cast<int>(setup.observation_size);
  rl::Rng init(rl::derive_seed(setup.seed, "init"));
  actor_.emplace(rl::sized_network(options_.actor, obs, action_size_, nn::Activation::kTanh), init);
  critic_.emplace(rl::sized_network(options_.critic, obs, 1, nn::Activation::kIdentity), init);
  log_std_ = nn::Parameter("log_std", 1, action_size_);
  log_std_.value.setConstant(static_cast<float>(options_.log_std_init));
  parameters_ = actor_->parameters();
  parameters_.insert(parameters_.end(), critic_->parameters().begin(), critic_->parameters().end());
  parameters_.push_back(&log_std_);
  adam_ = std::make_unique<nn::Adam>(parameters_, options_.adam);
  rollout_ = std::make_unique<rl::RolloutBuffer>(obs, action_size_, options_.rollout);
  explore_rng_ = rl::Rng(rl::derive_seed(setup.seed, "explore"));
  shuffle_rng_ = rl::Rng(rl::derive_seed(setup.seed, "shuffle"));
  observed_ = updates_ = 0;
  sample_.assign(action_size_, 0.0f);
  has_sample_ = false;
  unit_.resize(action_size_);
  order_.resize(options_.rollout);
}

void PpoLearner::act(std::span<const float> observation, ActMode mode, PolicyOutput& out) {
  if (!actor_) throw std::logic_error("ppo: act() before setup()");
  act_in_ = Eigen::Map<const nn::Matrix>(observation.data(), 1,
                                         static_cast<Eigen::Index>(observation.size()));
  act_tape_.clear();
  const nn::Matrix& mean = actor_->forward(act_tape_.input(act_in_)).value();
  for (int j = 0; j < action_size_; ++j) {
    if (mode == ActMode::kExplore) {
      const double std = std::exp(static_cast<double>(log_std_.value(0, j)));
      sample_[j] = static_cast<float>(mean(0, j) + std * explore_rng_.normal());
      unit_[j] = std::clamp(sample_[j], -1.0f, 1.0f);
    } else {
      unit_[j] = mean(0, j);
    }
  }
  has_sample_ = mode == ActMode::kExplore;
  scaling_.to_physical(unit_, out.continuous_only(action_size_));
}

void PpoLearner::observe(const Transition& t) {
  if (!rollout_) throw std::logic_error("ppo: observe() before setup()");
  const auto obs = static_cast<Eigen::Index>(t.observation.size());
  if (obs != actor_->input_size() || std::ssize(t.next_observation) != obs) {
    throw std::invalid_argument("ppo: observation of the wrong size");
  }
  scaling_.to_unit(t.action.continuous, unit_);
  bool sampled = has_sample_;
  for (int j = 0; j < action_size_ && sampled; ++j) {
    sampled = std::abs(std::clamp(sample_[j], -1.0f, 1.0f) - unit_[j]) <= kSameAction;
  }
  stored_action_ =
      Eigen::Map<const nn::Matrix>(sampled ? sample_.data() : unit_.data(), 1, action_size_);
  has_sample_ = false;
  // Row 0: z, row 1: z'; the actor sees z only.
  observe_in_.resize(2, obs);
  observe_in_.row(0) = Eigen::Map<const nn::Matrix>(t.observation.data(), 1, obs);
  observe_in_.row(1) = Eigen::Map<const nn::Matrix>(t.next_observation.data(), 1, obs);
  observe_tape_.clear();
  const nn::Var z = observe_tape_.input(observe_in_);
  const nn::Matrix& values = critic_->forward(z).value();
  const nn::Var mean = actor_->forward(observe_tape_.input(observe_in_.topRows(1)));
  const double log_prob = nn::gaussian_log_prob(observe_tape_.input(stored_action_), mean,
                                                observe_tape_.param(log_std_))
                              .value()(0, 0);
  rollout_->add(t.observation, {stored_action_.data(), static_cast<std::size_t>(action_size_)},
                log_prob, values(0, 0), values(1, 0), t.reward, t.terminated, t.truncated, t.steps);
  ++observed_;
}

UpdateStats PpoLearner::update() {
  UpdateStats stats;
  if (!rollout_ || !rollout_->full()) return stats;
  rollout_->compute_gae(options_.gamma, options_.gae_lambda);
  const int n = rollout_->size(), m = options_.minibatches;
  PpoLosses losses;
  for (int epoch = 0; epoch < options_.epochs; ++epoch) {
    // Fisher-Yates from the identity each epoch, so that the order is no state of its own.
    for (int i = 0; i < n; ++i) order_[i] = i;
    for (int i = n - 1; i > 0; --i) {
      std::swap(order_[i], order_[shuffle_rng_.uniform_index(static_cast<std::uint64_t>(i) + 1)]);
    }
    for (int k = 0; k < m; ++k) {
      const int begin = k * n / m, end = (k + 1) * n / m;
      rollout_->gather(std::span<const int>(order_).subspan(begin, end - begin), batch_);
      losses = train_minibatch(batch_);
      ++stats.updates;
    }
  }
  rollout_->clear();
  stats.values = {{"policy_loss", losses.policy},
                  {"value_loss", losses.value},
                  {"entropy", losses.entropy},
                  {"log_std_mean", log_std_.value.mean()}};
  return stats;
}

PpoLosses PpoLearner::train_minibatch(const rl::RolloutBatch& batch) {
  advantage_ = batch.advantage;
  const Eigen::Index b = advantage_.rows();
  if (options_.normalize_advantage && b > 1) {
    // (A - mean) / (std + 1e-8), the unbiased std as in the reference implementations.
    const double mean = advantage_.cast<double>().mean();
    const double var =
        (advantage_.cast<double>().array() - mean).square().sum() / static_cast<double>(b - 1);
    advantage_ = ((advantage_.cast<double>().array() - mean) / (std::sqrt(var) + 1e-8))
                     .cast<float>()
                     .matrix();
  }
  train_tape_.clear();
  const nn::Var z = train_tape_.input(batch.observation);
  const nn::Var log_std = train_tape_.param(log_std_);
  const nn::Var log_prob =
      nn::gaussian_log_prob(train_tape_.input(batch.action), actor_->forward(z), log_std);
  const nn::Var policy_loss =
      clipped_surrogate(log_prob, train_tape_.input(batch.log_prob), train_tape_.input(advantage_),
                        static_cast<float>(options_.clip_range));
  const nn::Var value_loss = nn::mse(critic_->forward(z), train_tape_.input(batch.value_target));
  // H = sum_j (l_j + (1 + log 2 pi) / 2) for a diagonal Gaussian.
  const float entropy_constant =
      0.5f * static_cast<float>(action_size_) * (1.0f + std::log(2.0f * std::numbers::pi_v<float>));
  const nn::Var entropy = nn::sum(log_std) + entropy_constant;
  const nn::Var loss = policy_loss + static_cast<float>(options_.value_coef) * value_loss -
                       static_cast<float>(options_.entropy_coef) * entropy;
  adam_->zero_grad();
  train_tape_.backward(loss);
  if (options_.grad_clip > 0) {
    nn::clip_grad_norm(parameters_, static_cast<float>(options_.grad_clip));
  }
  adam_->step();
  ++updates_;
  return {policy_loss.value()(0, 0), value_loss.value()(0, 0), entropy.value()(0, 0),
          loss.value()(0, 0)};
}

void PpoLearner::save_state(std::ostream& out) const {
  if (!actor_) throw std::logic_error("ppo: save_state() before setup()");
  rl::write_state(*this, out);
}

void PpoLearner::load_state(std::istream& in) {
  if (!actor_) throw std::logic_error("ppo: load_state() before setup()");
  rl::read_state(*this, in, "ppo state");
}

void PpoLearner::visit_state(rl::StateVisitor& v) {
  v.parameters("actor", actor_->parameters());
  v.parameters("critic", critic_->parameters());
  v.matrix("log_std", log_std_.value);
  v.object("adam", *adam_);
  v.object("rollout", *rollout_);
  v.rng("rng/explore", explore_rng_);
  v.rng("rng/shuffle", shuffle_rng_);
  v.integer("observed", observed_);
  v.integer("updates", updates_);
  v.values("sample", sample_);
  v.flag("has_sample", has_sample_);
}

}  // namespace mthrl::ppo
