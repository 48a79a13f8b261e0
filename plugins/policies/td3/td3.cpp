// td3: TD3 (and DDPG with mode: ddpg) for continuous control, with a pluggable bootstrap target.
// See README.md.

#include <memory>

#include "td3_learner.hpp"

namespace mthrl::td3 {

namespace {

std::vector<KeySpec> keys() {
  const Td3Options d;
  std::vector<KeySpec> k = {
      KeySpec::choice("mode", "td3", {"td3", "ddpg"})
          .doc("ddpg: one critic, no target smoothing, actor every step"),
      KeySpec::real("gamma", d.gamma).in_range(0, 1).doc("discount per low-level step"),
      KeySpec::integer("batch_size", d.batch_size).at_least(1).doc("transitions per update"),
      KeySpec::integer("buffer_capacity", d.buffer_capacity).at_least(1).doc("replay size"),
      KeySpec::real("exploration_sigma", d.exploration_sigma)
          .at_least(0)
          .doc("Gaussian exploration std, fraction of the half-range"),
      KeySpec::real("target_noise", d.target_noise)
          .at_least(0)
          .doc("target smoothing noise std, fraction of the half-range"),
      KeySpec::real("target_noise_clip", d.target_noise_clip)
          .at_least(0)
          .doc("target smoothing noise clip, fraction of the half-range"),
      KeySpec::integer("policy_delay", d.policy_delay)
          .at_least(1)
          .doc("critic updates per actor update (td3)"),
  };
  // Network and optimiser keys shared with the other learners: actor.hidden, actor.activation,
  // actor.lr, actor.lr_final, actor.lr_decay_steps, actor.grad_clip (and critic.*). TD3 does not
  // clip gradients by default.
  for (auto&& more :
       {rl::network_keys("actor", {256, 256}, "relu"), rl::adam_keys("actor", 3e-4, 0),
        rl::network_keys("critic", {256, 256}, "relu"), rl::adam_keys("critic", 3e-4, 0),
        rl::train_cadence_keys(d.cadence), rl::target_sync_keys(d.target)}) {
    k.insert(k.end(), more.begin(), more.end());
  }
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Td3Options o;
  o.ddpg = s.string("mode") == "ddpg";
  o.actor = rl::read_hidden_network(s, "actor");
  o.critic = rl::read_hidden_network(s, "critic");
  o.actor_adam = rl::read_adam(s, "actor");
  o.critic_adam = rl::read_adam(s, "critic");
  o.actor_grad_clip = s.real("actor.grad_clip");
  o.critic_grad_clip = s.real("critic.grad_clip");
  o.gamma = s.real("gamma");
  o.batch_size = static_cast<int>(s.integer("batch_size"));
  o.buffer_capacity = s.integer("buffer_capacity");
  o.exploration_sigma = s.real("exploration_sigma");
  o.target_noise = s.real("target_noise");
  o.target_noise_clip = s.real("target_noise_clip");
  o.policy_delay = static_cast<int>(s.integer("policy_delay"));
  o.cadence = rl::read_train_cadence(s);
  o.target = rl::read_target_sync(s);
  return std::make_unique<Td3Learner>(o);
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "td3",
                                  "1.0.0",
                                  "TD3 / DDPG continuous control with a pluggable bootstrap target",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::td3

MTHRL_PLUGIN(mthrl::td3::describe)
