// sac: tanh-Gaussian soft actor-critic with twin critics and automatic temperature, with a
// pluggable bootstrap target. See README.md.

#include <memory>

#include "mthrl/rl/net_keys.hpp"
#include "sac_learner.hpp"

namespace mthrl::sac {

namespace {

std::vector<KeySpec> keys() {
  const SacOptions d;
  std::vector<KeySpec> k = {
      KeySpec::real("alpha_lr", 3e-4).above(0).doc("temperature Adam learning rate"),
      KeySpec::real("gamma", d.gamma).in_range(0, 1).doc("discount per low-level step"),
      KeySpec::integer("batch_size", d.batch_size).at_least(1).doc("transitions per update"),
      KeySpec::integer("buffer_capacity", d.buffer_capacity).at_least(1).doc("replay size"),
      KeySpec::real("initial_alpha", d.initial_alpha).above(0).doc("starting temperature"),
      KeySpec::boolean("auto_alpha", d.auto_alpha).doc("tune alpha towards the target entropy"),
      KeySpec::real("target_entropy", 0)
          .doc("target entropy; 0 means -dim(action), the usual choice"),
  };
  for (auto&& more :
       {rl::network_keys("actor", {256, 256}, "relu"), rl::adam_keys("actor", 3e-4, 0),
        rl::network_keys("critic", {256, 256}, "relu"), rl::adam_keys("critic", 3e-4, 0),
        rl::train_cadence_keys(d.cadence), rl::target_sync_keys(d.target)}) {
    k.insert(k.end(), more.begin(), more.end());
  }
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  SacOptions o;
  o.actor = rl::read_hidden_network(s, "actor");
  o.critic = rl::read_hidden_network(s, "critic");
  o.actor_adam = rl::read_adam(s, "actor");
  o.critic_adam = rl::read_adam(s, "critic");
  o.actor_grad_clip = s.real("actor.grad_clip");
  o.critic_grad_clip = s.real("critic.grad_clip");
  o.alpha_adam.lr = nn::LrSchedule::constant(s.real("alpha_lr"));
  o.gamma = s.real("gamma");
  o.batch_size = static_cast<int>(s.integer("batch_size"));
  o.buffer_capacity = s.integer("buffer_capacity");
  o.initial_alpha = s.real("initial_alpha");
  o.auto_alpha = s.boolean("auto_alpha");
  if (s.real("target_entropy") != 0) o.target_entropy = s.real("target_entropy");
  o.cadence = rl::read_train_cadence(s);
  o.target = rl::read_target_sync(s);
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
