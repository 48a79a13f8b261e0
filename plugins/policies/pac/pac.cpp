// pac: parameterized actor-critic for hybrid (option, parameters) actions: MP-DQN by default,
// P-DQN as an option; the high level of MTHRL and RL-PTA. See README.md.

#include <memory>

#include "mthrl/rl/net_keys.hpp"
#include "pac_policy.hpp"

namespace mthrl::pac {

namespace {

const KeyTable<Options>& keys() {
  using O = Options;
  static const KeyTable<O> table = [] {
    KeyTable<O> t;
    t.include(&O::actor, rl::network_keys("actor"));
    t.include(&O::critic, rl::network_keys("critic"));
    t.include(rl::optimizer_keys("actor", &O::actor_adam, &O::actor_grad_clip));
    t.include(rl::optimizer_keys("critic", &O::critic_adam, &O::critic_grad_clip));
    t.add(KeySpec::choice("architecture", &O::multi_pass, {{"multi_pass", true}, {"pdqn", false}})
              .doc("MP-DQN (K passes, no coupling between options) or P-DQN (one pass)"));
    t.add(KeySpec::choice(
              "bounds", &O::bounds,
              {{"inverting_gradients", BoundMode::kInvertingGradients}, {"tanh", BoundMode::kTanh}})
              .doc("how parameters stay in their bounds: inverting gradients or a tanh output"));
    t.add(KeySpec::choice("loss", &O::huber, {{"mse", false}, {"huber", true}}).doc("critic loss"));
    t.add(KeySpec::integer("n_step", &O::n_step).in_range(1, 100).doc("n-step returns; 1: off"));
    t.include(&O::replay, rl::replay_keys());
    t.include("epsilon", &O::epsilon,
              rl::schedule_keys("epsilon of epsilon-greedy over options", 0, 1));
    t.include(
        "param_noise", &O::param_noise,
        rl::schedule_keys("std of the Gaussian parameter noise (normalised [-1, 1] units)", 0, 10));
    return t;
  }();
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "pac",
                                  "1.0.0",
                                  "parameterized actor-critic (MP-DQN / P-DQN) for hybrid actions",
                                  keys().specs(),
                                  make_factory<PacPolicy>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::pac

MTHRL_PLUGIN(mthrl::pac::describe)
