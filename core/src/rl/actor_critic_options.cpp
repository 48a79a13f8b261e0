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
  std::vector<KeySpec> k = {
      KeySpec::real("gamma", d.gamma).in_range(0, 1).doc("discount per low-level step"),
      KeySpec::integer("batch_size", d.batch_size).at_least(1).doc("transitions per update"),
      KeySpec::integer("buffer_capacity", d.buffer_capacity).at_least(1).doc("replay size"),
  };
  for (auto&& more : {network_keys("actor", hidden_widths(d.actor),
                                   std::string(to_string(d.actor.hidden_activation))),
                      adam_keys("actor", d.actor_adam.lr.initial, d.actor_grad_clip),
                      network_keys("critic", hidden_widths(d.critic),
                                   std::string(to_string(d.critic.hidden_activation))),
                      adam_keys("critic", d.critic_adam.lr.initial, d.critic_grad_clip),
                      train_cadence_keys(d.cadence), target_sync_keys(d.target)}) {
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
  o.gamma = s.real("gamma");
  o.batch_size = static_cast<int>(s.integer("batch_size"));
  o.buffer_capacity = s.integer("buffer_capacity");
  o.cadence = read_train_cadence(s);
  o.target = read_target_sync(s);
}

}  // namespace mthrl::rl
