#include "mthrl/runner/runner_options.hpp"

#include "mthrl/config/key_table.hpp"

namespace mthrl::runner {
namespace {

const KeyTable<RunnerOptions>& key_table() {
  using O = RunnerOptions;
  static const KeyTable<O> table = {
      KeySpec::integer("episodes", &O::episodes).at_least(0).doc("training episodes"),
      KeySpec::integer("seed", &O::seed)
          .at_least(0)
          .doc("the run's seed: every random stream derives from it"),
      KeySpec::integer("n_max", &O::n_max)
          .in_range(1, 1000)
          .doc("low-level steps per high-level decision at most (1: a decision every step)"),
      KeySpec::integer("eval_every", &O::eval_every)
          .at_least(0)
          .doc("validation every this many training episodes (0: never)"),
      KeySpec::integer("eval_episodes", &O::eval_episodes)
          .at_least(1)
          .doc("validation episodes each time, greedy, on seeds disjoint from training and test"),
      KeySpec::integer("checkpoint_every", &O::checkpoint_every)
          .at_least(0)
          .doc("write the model every this many episodes (0: only at the end)"),
      KeySpec::real("r_vio", &O::r_vio).doc("r_h of a segment that ends in a violation (Eq. 2)"),
      KeySpec::choice(
          "high_discount", &O::high_discount,
          {{"per_decision", HighDiscount::kPerDecision}, {"per_step", HighDiscount::kPerStep}})
          .doc("high-level discount: gamma per decision (Eq. 1, 3, 13) or gamma^n (SMDP)"),
      KeySpec::choice("low_bootstrap", &O::low_bootstrap,
                      {{"high_target_guidance", LowBootstrap::kHighTargetGuidance},
                       {"high_value", LowBootstrap::kHighValue},
                       {"stored", LowBootstrap::kStored}})
          .doc("low-level target at a termination: guidance of pi^h_* at s' (Eq. 7, 15), "
               "Skill-Critic's (1-beta) Q_low' + beta Q_high', or the stored next state"),
  };
  return table;
}

}  // namespace

std::vector<KeySpec> runner_keys() { return key_table().specs(); }

RunnerOptions read_runner_options(const Settings& settings) { return key_table().read(settings); }

}  // namespace mthrl::runner
