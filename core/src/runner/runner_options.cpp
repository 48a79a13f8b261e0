#include "mthrl/runner/runner_options.hpp"

namespace mthrl::runner {

std::vector<KeySpec> runner_keys() {
  const RunnerOptions d;
  return {
      KeySpec::integer("episodes", d.episodes).at_least(0).doc("training episodes"),
      KeySpec::integer("seed", static_cast<std::int64_t>(d.seed))
          .at_least(0)
          .doc("the run's seed: every random stream derives from it"),
      KeySpec::integer("n_max", d.n_max)
          .in_range(1, 1000)
          .doc("low-level steps per high-level decision at most (1: a decision every step)"),
      KeySpec::integer("eval_every", d.eval_every)
          .at_least(0)
          .doc("validation every this many training episodes (0: never)"),
      KeySpec::integer("eval_episodes", d.eval_episodes)
          .at_least(1)
          .doc("validation episodes each time, greedy, on seeds disjoint from training and test"),
      KeySpec::integer("checkpoint_every", d.checkpoint_every)
          .at_least(0)
          .doc("write the model every this many episodes (0: only at the end)"),
      KeySpec::real("r_vio", d.r_vio).doc("r_h of a segment that ends in a violation (Eq. 2)"),
      KeySpec::choice("high_discount", "per_decision", {"per_decision", "per_step"})
          .doc("high-level discount: gamma per decision (Eq. 1, 3, 13) or gamma^n (SMDP)"),
      KeySpec::choice("low_bootstrap", "high_target_guidance",
                      {"high_target_guidance", "high_value", "stored"})
          .doc("low-level target at a termination: guidance of pi^h_* at s' (Eq. 7, 15), "
               "Skill-Critic's (1-beta) Q_low' + beta Q_high', or the stored next state"),
  };
}

RunnerOptions read_runner_options(const Settings& s) {
  RunnerOptions o;
  o.episodes = s.integer("episodes");
  o.seed = static_cast<std::uint64_t>(s.integer("seed"));
  o.n_max = static_cast<int>(s.integer("n_max"));
  o.eval_every = s.integer("eval_every");
  o.eval_episodes = static_cast<int>(s.integer("eval_episodes"));
  o.checkpoint_every = s.integer("checkpoint_every");
  o.r_vio = s.real("r_vio");
  o.high_discount =
      s.string("high_discount") == "per_step" ? HighDiscount::kPerStep : HighDiscount::kPerDecision;
  const std::string& b = s.string("low_bootstrap");
  o.low_bootstrap = b == "high_value" ? LowBootstrap::kHighValue
                    : b == "stored"   ? LowBootstrap::kStored
                                      : LowBootstrap::kHighTargetGuidance;
  return o;
}

}  // namespace mthrl::runner
