// td3: TD3 (and DDPG with mode: ddpg) for continuous control, with a pluggable bootstrap target.
// See README.md.

#include <memory>

#include "td3_learner.hpp"

namespace mthrl::td3 {

namespace {

std::vector<std::int64_t> to_int64(const std::vector<int>& v) { return {v.begin(), v.end()}; }
std::vector<int> to_int(const std::vector<std::int64_t>& v) { return {v.begin(), v.end()}; }

std::vector<KeySpec> keys() {
  const Td3Options d;
  std::vector<KeySpec> k = {
      KeySpec::choice("mode", "td3", {"td3", "ddpg"})
          .doc("ddpg: one critic, no target smoothing, actor every step"),
      KeySpec::int_list("actor_hidden", to_int64(d.actor_hidden)).at_least(1).doc("actor widths"),
      KeySpec::int_list("critic_hidden", to_int64(d.critic_hidden))
          .at_least(1)
          .doc("critic widths"),
      KeySpec::choice("activation", "relu", {"relu", "leaky_relu", "tanh"})
          .doc("hidden activation"),
      KeySpec::real("actor_lr", d.actor_lr).above(0).doc("actor Adam learning rate"),
      KeySpec::real("critic_lr", d.critic_lr).above(0).doc("critic Adam learning rate"),
      KeySpec::real("lr_final_fraction", d.lr_final_fraction)
          .in_range(0, 1)
          .doc("learning rates decay linearly to this fraction (1: constant)"),
      KeySpec::integer("lr_decay_updates", d.lr_decay_updates)
          .at_least(0)
          .doc("gradient updates over which the learning rates decay"),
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
  for (KeySpec& c : rl::train_cadence_keys(d.cadence)) k.push_back(std::move(c));
  for (KeySpec& t : rl::target_sync_keys(d.target)) k.push_back(std::move(t));
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Td3Options o;
  o.ddpg = s.string("mode") == "ddpg";
  o.actor_hidden = to_int(s.integers("actor_hidden"));
  o.critic_hidden = to_int(s.integers("critic_hidden"));
  o.activation = *nn::parse_activation(s.string("activation"));
  o.actor_lr = s.real("actor_lr");
  o.critic_lr = s.real("critic_lr");
  o.lr_final_fraction = s.real("lr_final_fraction");
  o.lr_decay_updates = s.integer("lr_decay_updates");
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
