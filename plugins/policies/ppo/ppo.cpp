// ppo: Gaussian PPO with GAE, clipped surrogate, state-independent log-std and tanh mean: the
// flat baseline. See README.md.

#include <memory>

#include "mthrl/rl/net_keys.hpp"
#include "ppo_learner.hpp"

namespace mthrl::ppo {

namespace {

std::vector<KeySpec> keys() {
  const PpoOptions d;
  std::vector<KeySpec> k = {
      KeySpec::real("log_std_init", d.log_std_init).doc("initial log-std of every action dim"),
      KeySpec::integer("rollout", d.rollout).in_range(1, 1 << 24).doc("steps per rollout"),
      KeySpec::integer("epochs", d.epochs).at_least(1).doc("passes over each rollout"),
      KeySpec::integer("minibatches", d.minibatches)
          .at_least(1)
          .doc("minibatches per epoch (<= rollout)"),
      KeySpec::real("clip_range", d.clip_range).above(0).doc("eps of clip(rho, 1 - eps, 1 + eps)"),
      KeySpec::real("value_coef", d.value_coef).at_least(0).doc("c_v of the value loss"),
      KeySpec::real("entropy_coef", d.entropy_coef).at_least(0).doc("c_e of the entropy bonus"),
      KeySpec::real("gamma", d.gamma).in_range(0, 1).doc("discount per step"),
      KeySpec::real("gae_lambda", d.gae_lambda).in_range(0, 1).doc("lambda of GAE"),
      KeySpec::boolean("normalize_advantage", d.normalize_advantage)
          .doc("normalise advantages per minibatch"),
  };
  for (auto&& more :
       {rl::network_keys("actor", {256, 256}, "leaky_relu"),
        rl::network_keys("critic", {256, 256}, "leaky_relu"), rl::adam_keys("optimizer", 4e-4)}) {
    k.insert(k.end(), more.begin(), more.end());
  }
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  PpoOptions o;
  // Hidden layers only: the input and output sizes come with setup().
  o.actor = rl::read_hidden_network(s, "actor");
  o.critic = rl::read_hidden_network(s, "critic");
  o.adam = rl::read_adam(s, "optimizer");
  o.grad_clip = s.real("optimizer.grad_clip");
  o.log_std_init = s.real("log_std_init");
  o.rollout = static_cast<int>(s.integer("rollout"));
  o.epochs = static_cast<int>(s.integer("epochs"));
  o.minibatches = static_cast<int>(s.integer("minibatches"));
  o.clip_range = s.real("clip_range");
  o.value_coef = s.real("value_coef");
  o.entropy_coef = s.real("entropy_coef");
  o.gamma = s.real("gamma");
  o.gae_lambda = s.real("gae_lambda");
  o.normalize_advantage = s.boolean("normalize_advantage");
  return std::make_unique<PpoLearner>(o);
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "ppo",
                                  "1.0.0",
                                  "Gaussian PPO with GAE, clipped surrogate, tanh mean",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::ppo

MTHRL_PLUGIN(mthrl::ppo::describe)
