// dqn: Double DQN with an optional dueling head, for discrete high levels (Gen-H-RL, Class-HRL,
// MHRL-I). See README.md.

#include <memory>

#include "dqn_policy.hpp"
#include "mthrl/rl/net_keys.hpp"

namespace mthrl::dqn {

namespace {

std::vector<KeySpec> keys() {
  const Options d;
  std::vector<KeySpec> k = rl::network_keys("q", {256, 256}, "relu");
  const auto append = [&k](std::vector<KeySpec> more) {
    k.insert(k.end(), more.begin(), more.end());
  };
  append({
      KeySpec::boolean("q.dueling", d.dueling).doc("dueling head: Q = V + A - mean(A)"),
      KeySpec::boolean("double_q", d.double_q)
          .doc("Double DQN target (online net selects, target net evaluates); false: max Q_target"),
      KeySpec::choice("loss", "huber", {"huber", "mse"}).doc("TD loss"),
      KeySpec::real("huber_delta", d.huber_delta).above(0).doc("Huber threshold"),
      KeySpec::integer("n_step", d.n_step).in_range(1, 100).doc("n-step returns; 1: off"),
  });
  append(rl::adam_keys("q", 1e-4));
  append(rl::replay_keys(d.replay));
  append(rl::schedule_keys("epsilon", d.epsilon, "epsilon of epsilon-greedy", 0, 1));
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Options o;
  o.hidden = rl::read_hidden(s, "q");
  o.activation = *nn::parse_activation(s.string("q.activation"));
  o.dueling = s.boolean("q.dueling");
  o.adam = rl::read_adam(s, "q");
  o.grad_clip = s.real("q.grad_clip");
  o.double_q = s.boolean("double_q");
  o.loss = s.string("loss") == "mse" ? Loss::kMse : Loss::kHuber;
  o.huber_delta = s.real("huber_delta");
  o.n_step = static_cast<int>(s.integer("n_step"));
  o.replay = rl::read_replay(s);
  o.epsilon = rl::read_schedule(s, "epsilon");
  return std::make_unique<DqnPolicy>(std::move(o));
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "dqn",
                                  "1.0.0",
                                  "Double DQN with optional dueling head over discrete options",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::dqn

MTHRL_PLUGIN(mthrl::dqn::describe)
