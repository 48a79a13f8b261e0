#include "mthrl/rl/actor_critic_options.hpp"

#include <string>

#include "mthrl/rl/net_keys.hpp"

namespace mthrl::rl {

namespace {

std::vector<std::int64_t> hidden_widths(const nn::MlpSpec& spec) {
  return {spec.widths.begin(), spec.widths.end()};
}

}  // namespace

std::vector<KeySpec> actor_critic_keys(const ActorCriticOptions& d) {
  std::vector<KeySpec> k = replay_keys(d.replay);
  for (auto&& more : {network_keys("actor", hidden_widths(d.actor),
                                   std::string(to_string(d.actor.hidden_activation))),
                      adam_keys("actor", d.actor_adam.lr.initial, d.actor_grad_clip),
                      network_keys("critic", hidden_widths(d.critic),
                                   std::string(to_string(d.critic.hidden_activation))),
                      adam_keys("critic", d.critic_adam.lr.initial, d.critic_grad_clip)}) {
    k.insert(k.end(), more.begin(), more.end());
  }
  return k;
}

void read_actor_critic(const Settings& s, ActorCriticOptions& o) {
  o.actor = read_hidden_network(s, "actor");
  o.critic = read_hidden_network(s, "critic");
  o.actor_adam = read_adam(s, "actor");
  o.critic_adam = read_adam(s, "critic");
  o.actor_grad_clip = s.real("actor.grad_clip");
  o.critic_grad_clip = s.real("critic.grad_clip");
  o.replay = read_replay(s);
}

}  // namespace mthrl::rl
