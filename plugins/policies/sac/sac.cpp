// sac: tanh-Gaussian soft actor-critic with twin critics and automatic temperature, with a
// pluggable bootstrap target. See README.md.

#include <memory>

#include "sac_learner.hpp"

namespace mthrl::sac {

namespace {

std::vector<KeySpec> keys() {
  const SacOptions d;
  std::vector<KeySpec> k = {
      KeySpec::real("alpha_lr", 3e-4).above(0).doc("temperature Adam learning rate"),
      KeySpec::real("initial_alpha", d.initial_alpha).above(0).doc("starting temperature"),
      KeySpec::boolean("auto_alpha", d.auto_alpha).doc("tune alpha towards the target entropy"),
      KeySpec::real("target_entropy", 0)
          .doc("target entropy; 0 means -dim(action), the usual choice"),
  };
  // gamma, batch_size, buffer_size, actor.*, critic.*, train.*, target.*: shared with td3.
  const std::vector<KeySpec> shared = rl::actor_critic_keys(d);
  k.insert(k.end(), shared.begin(), shared.end());
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  SacOptions o;
  rl::read_actor_critic(s, o);
  o.alpha_adam.lr = nn::LrSchedule::constant(s.real("alpha_lr"));
  o.initial_alpha = s.real("initial_alpha");
  o.auto_alpha = s.boolean("auto_alpha");
  if (s.real("target_entropy") != 0) o.target_entropy = s.real("target_entropy");
  return std::make_unique<SacLearner>(o);
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "sac",
                                  "1.0.0",
                                  "tanh-Gaussian SAC, twin critics, automatic temperature",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::sac

MTHRL_PLUGIN(mthrl::sac::describe)
