// sac: tanh-Gaussian soft actor-critic with twin critics and automatic temperature, with a
// pluggable bootstrap target. See README.md.

#include <memory>
#include <optional>

#include "sac_learner.hpp"

namespace mthrl::sac {

namespace {

const KeyTable<SacOptions>& keys() {
  using O = SacOptions;
  // Its own keys, then gamma, batch_size, buffer_size, actor.*, critic.*, train.*, target.*: shared
  // with td3.
  static const KeyTable<O> table =
      KeyTable<O>{
          KeySpec::real<O>(
              "alpha_lr", [](const O& o) { return o.alpha_adam.lr.initial; },
              [](O& o, double lr) { o.alpha_adam.lr = nn::LrSchedule::constant(lr); })
              .above(0)
              .doc("temperature Adam learning rate"),
          KeySpec::real("initial_alpha", &O::initial_alpha).above(0).doc("starting temperature"),
          KeySpec::boolean("auto_alpha", &O::auto_alpha)
              .doc("tune alpha towards the target entropy"),
          KeySpec::real<O>(
              "target_entropy", [](const O& o) { return o.target_entropy.value_or(0); },
              [](O& o, double h) { o.target_entropy = h != 0 ? std::optional(h) : std::nullopt; })
              .doc("target entropy; 0 means -dim(action), the usual choice"),
      }
          .include(rl::actor_critic_keys());
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "sac",
                                  "1.0.0",
                                  "tanh-Gaussian SAC, twin critics, automatic temperature",
                                  keys().specs(),
                                  make_factory<SacLearner>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::sac

MTHRL_PLUGIN(mthrl::sac::describe)
