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
  // gamma, batch_size, buffer_size, actor.*, critic.*, train.*, target.*: shared with sac.
  // TD3 does not clip gradients by default.
  const std::vector<KeySpec> shared = rl::actor_critic_keys(d);
  k.insert(k.end(), shared.begin(), shared.end());
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Td3Options o;
  rl::read_actor_critic(s, o);
  o.ddpg = s.string("mode") == "ddpg";
  o.exploration_sigma = s.real("exploration_sigma");
  o.target_noise = s.real("target_noise");
  o.target_noise_clip = s.real("target_noise_clip");
  o.policy_delay = static_cast<int>(s.integer("policy_delay"));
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
