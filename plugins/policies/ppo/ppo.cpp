// ppo: Gaussian PPO with GAE, clipped surrogate, state-independent log-std and tanh mean: the
// flat baseline. See README.md.

#include <memory>

#include "mthrl/rl/net_keys.hpp"
#include "ppo_learner.hpp"

namespace mthrl::ppo {

namespace {

const KeyTable<PpoOptions>& keys() {
  using O = PpoOptions;
  static const KeyTable<O> table = [] {
    KeyTable<O> t = {
        KeySpec::real("log_std_init", &O::log_std_init).doc("initial log-std of every action dim"),
        KeySpec::integer("rollout", &O::rollout).in_range(1, 1 << 24).doc("steps per rollout"),
        KeySpec::integer("epochs", &O::epochs).at_least(1).doc("passes over each rollout"),
        KeySpec::integer("minibatches", &O::minibatches)
            .at_least(1)
            .doc("minibatches per epoch (<= rollout)"),
        KeySpec::real("clip_range", &O::clip_range)
            .above(0)
            .doc("eps of clip(rho, 1 - eps, 1 + eps)"),
        KeySpec::real("value_coef", &O::value_coef).at_least(0).doc("c_v of the value loss"),
        KeySpec::real("entropy_coef", &O::entropy_coef).at_least(0).doc("c_e of the entropy bonus"),
        KeySpec::real("gamma", &O::gamma).in_range(0, 1).doc("discount per step"),
        KeySpec::real("gae_lambda", &O::gae_lambda).in_range(0, 1).doc("lambda of GAE"),
        KeySpec::boolean("normalize_advantage", &O::normalize_advantage)
            .doc("normalise advantages per minibatch"),
    };
    // Hidden layers only: the input and output sizes come with setup().
    t.include(&O::actor, rl::network_keys("actor"));
    t.include(&O::critic, rl::network_keys("critic"));
    t.include(rl::optimizer_keys("optimizer", &O::adam, &O::grad_clip));
    return t;
  }();
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "ppo",
                                  "1.0.0",
                                  "Gaussian PPO with GAE, clipped surrogate, tanh mean",
                                  keys().specs(),
                                  make_factory<PpoLearner>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::ppo

MTHRL_PLUGIN(mthrl::ppo::describe)
