// dqn: Double DQN with an optional dueling head, for discrete high levels (Gen-H-RL, Class-HRL,
// MHRL-I). See README.md.

#include <memory>

#include "dqn_policy.hpp"
#include "mthrl/rl/net_keys.hpp"

namespace mthrl::dqn {

namespace {

const KeyTable<Options>& keys() {
  using O = Options;
  static const KeyTable<O> table = [] {
    KeyTable<O> t;
    t.include(&O::q, rl::network_keys("q"));
    t.add(KeySpec::boolean("q.dueling", &O::dueling).doc("dueling head: Q = V + A - mean(A)"));
    t.add(KeySpec::boolean("double_q", &O::double_q)
              .doc("Double DQN target (online net selects, target net evaluates); false: max "
                   "Q_target"));
    t.add(KeySpec::choice("loss", &O::loss, {{"huber", Loss::kHuber}, {"mse", Loss::kMse}})
              .doc("TD loss"));
    t.add(KeySpec::real("huber_delta", &O::huber_delta).above(0).doc("Huber threshold"));
    t.add(KeySpec::integer("n_step", &O::n_step).in_range(1, 100).doc("n-step returns; 1: off"));
    t.include(rl::optimizer_keys("q", &O::adam, &O::grad_clip));
    t.include(&O::replay, rl::replay_keys());
    t.include("epsilon", &O::epsilon, rl::schedule_keys("epsilon of epsilon-greedy", 0, 1));
    return t;
  }();
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "dqn",
                                  "1.0.0",
                                  "Double DQN with optional dueling head over discrete options",
                                  keys().specs(),
                                  make_factory<DqnPolicy>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::dqn

MTHRL_PLUGIN(mthrl::dqn::describe)
