#include "mthrl/rl/actor_critic_options.hpp"

#include "mthrl/rl/net_keys.hpp"

namespace mthrl::rl {

const KeyTable<ActorCriticOptions>& actor_critic_keys() {
  using O = ActorCriticOptions;
  static const KeyTable<O> table = [] {
    KeyTable<O> t;
    t.include(&O::replay, replay_keys());
    t.include(&O::actor, network_keys("actor"));
    t.include(optimizer_keys("actor", &O::actor_adam, &O::actor_grad_clip));
    t.include(&O::critic, network_keys("critic"));
    t.include(optimizer_keys("critic", &O::critic_adam, &O::critic_grad_clip));
    return t;
  }();
  return table;
}

}  // namespace mthrl::rl
