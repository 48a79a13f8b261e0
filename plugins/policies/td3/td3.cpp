// td3: TD3 (and DDPG with mode: ddpg) for continuous control, with a pluggable bootstrap target.
// See README.md.

#include <memory>

#include "td3_learner.hpp"

namespace mthrl::td3 {

namespace {

const KeyTable<Td3Options>& keys() {
  using O = Td3Options;
  // Its own keys, then gamma, batch_size, buffer_size, actor.*, critic.*, train.*, target.*: shared
  // with sac. TD3 does not clip gradients by default.
  static const KeyTable<O> table =
      KeyTable<O>{
          KeySpec::choice("mode", &O::ddpg, {{"td3", false}, {"ddpg", true}})
              .doc("ddpg: one critic, no target smoothing, actor every step"),
          KeySpec::real("exploration_sigma", &O::exploration_sigma)
              .at_least(0)
              .doc("Gaussian exploration std, fraction of the half-range"),
          KeySpec::real("target_noise", &O::target_noise)
              .at_least(0)
              .doc("target smoothing noise std, fraction of the half-range"),
          KeySpec::real("target_noise_clip", &O::target_noise_clip)
              .at_least(0)
              .doc("target smoothing noise clip, fraction of the half-range"),
          KeySpec::integer("policy_delay", &O::policy_delay)
              .at_least(1)
              .doc("critic updates per actor update (td3)"),
      }
          .include(rl::actor_critic_keys());
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "td3",
                                  "1.0.0",
                                  "TD3 / DDPG continuous control with a pluggable bootstrap target",
                                  keys().specs(),
                                  make_factory<Td3Learner>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::td3

MTHRL_PLUGIN(mthrl::td3::describe)
