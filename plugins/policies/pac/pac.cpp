// pac: parameterized actor-critic for hybrid (option, parameters) actions: MP-DQN by default,
// P-DQN as an option; the high level of MTHRL and RL-PTA. See README.md.

#include <memory>

#include "mthrl/rl/net_keys.hpp"
#include "pac_policy.hpp"

namespace mthrl::pac {

namespace {

std::vector<KeySpec> keys() {
  const Options d;
  std::vector<KeySpec> k;
  const auto append = [&k](std::vector<KeySpec> more) {
    k.insert(k.end(), more.begin(), more.end());
  };
  append(rl::network_keys("actor", {256, 128}, "relu"));
  append(rl::network_keys("critic", {256, 128}, "relu"));
  append(rl::adam_keys("actor", 1e-4));
  append(rl::adam_keys("critic", 1e-4));
  append({
      KeySpec::choice("architecture", "multi_pass", {"multi_pass", "pdqn"})
          .doc("MP-DQN (K passes, no coupling between options) or P-DQN (one pass)"),
      KeySpec::choice("bounds", "inverting_gradients", {"inverting_gradients", "tanh"})
          .doc("how parameters stay in their bounds: inverting gradients or a tanh output"),
      KeySpec::choice("loss", "mse", {"mse", "huber"}).doc("critic loss"),
      KeySpec::integer("n_step", d.n_step).in_range(1, 100).doc("n-step returns; 1: off"),
  });
  append(rl::replay_keys(d.replay));
  append(rl::schedule_keys("epsilon", d.epsilon, "epsilon of epsilon-greedy over options", 0, 1));
  append(rl::schedule_keys("param_noise", d.param_noise,
                           "std of the Gaussian parameter noise (normalised [-1, 1] units)", 0,
                           10));
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Options o;
  o.actor_hidden = rl::read_hidden(s, "actor");
  o.critic_hidden = rl::read_hidden(s, "critic");
  o.activation = *nn::parse_activation(s.string("actor.activation"));
  o.critic_activation = *nn::parse_activation(s.string("critic.activation"));
  o.actor_adam = rl::read_adam(s, "actor");
  o.critic_adam = rl::read_adam(s, "critic");
  o.actor_grad_clip = s.real("actor.grad_clip");
  o.critic_grad_clip = s.real("critic.grad_clip");
  o.multi_pass = s.string("architecture") == "multi_pass";
  o.bounds = s.string("bounds") == "tanh" ? BoundMode::kTanh : BoundMode::kInvertingGradients;
  o.huber = s.string("loss") == "huber";
  o.n_step = static_cast<int>(s.integer("n_step"));
  o.replay = rl::read_replay(s);
  o.epsilon = rl::read_schedule(s, "epsilon");
  o.param_noise = rl::read_schedule(s, "param_noise");
  return std::make_unique<PacPolicy>(std::move(o));
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "pac",
                                  "1.0.0",
                                  "parameterized actor-critic (MP-DQN / P-DQN) for hybrid actions",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::pac

MTHRL_PLUGIN(mthrl::pac::describe)
