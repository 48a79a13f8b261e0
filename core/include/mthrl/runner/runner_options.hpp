#pragma once
// The `runner:` section of an experiment config: how the multi-timescale loop of Algorithm 1
// (runner.hpp) trains and evaluates. It is strict like the plugin sections (schema.hpp validates
// it against runner_keys()); every key has one home, so a learner's warm-up stays its own
// `train.start` and the safety module owns its eta schedule.
//
//   runner:
//     episodes: 2000          # training episodes
//     seed: 0                 # every random stream of the run derives from it
//     n_max: 10               # low-level steps per high-level decision at most (1: every step)
//     eval_every: 100         # validation every this many episodes (0: never)
//     eval_episodes: 10       # validation episodes each time
//     checkpoint_every: 100   # write the model every this many episodes (0: only at the end)
//     r_vio: -10              # r_h of a segment that ends in a violation (Eq. 2)
//     high_discount: per_decision   # gamma per decision (Eq. 1, 3, 13) or per_step (SMDP)
//     low_bootstrap: high_target_guidance   # the low-level target at a termination (Eq. 7, 15)

#include <cstdint>
#include <vector>

#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/settings.hpp"
#include "mthrl/export.hpp"
#include "mthrl/runner/shaping.hpp"

namespace mthrl::runner {

// How a high-level transition is discounted: gamma once per decision (the paper's Eq. 1, 3 and
// 13: Transition::steps = 1), or gamma^n for a decision that lasted n low-level steps (SMDP).
enum class HighDiscount { kPerDecision, kPerStep };

// The low-level critic target where the high level terminated at s':
//   kHighTargetGuidance  z' = (s', G') with G' the guidance of the high-level TARGET policy at s'
//                        (Eq. 7 and 15; MTHRL, MHRL-I, Class-HRL);
//   kHighValue           (1 - beta) Q_low'(z') + beta Q_high'(s', pi^h_*(s')) (Skill-Critic);
//   kStored              the stored z' (the guidance that was being tracked), as a flat learner.
enum class LowBootstrap { kHighTargetGuidance, kHighValue, kStored };

struct RunnerOptions {
  std::int64_t episodes = 2000;
  std::uint64_t seed = 0;
  int n_max = 10;
  std::int64_t eval_every = 100;
  int eval_episodes = 10;
  std::int64_t checkpoint_every = 100;
  double r_vio = -10.0;
  HighDiscount high_discount = HighDiscount::kPerDecision;
  LowBootstrap low_bootstrap = LowBootstrap::kHighTargetGuidance;
  // The training-only reward terms of the optional shaping: section (shaping.hpp); not runner
  // keys, and all 0 (the paper's reward) unless that section sets them.
  Shaping shaping{};
};

// The declared keys of the runner section (one table binds each to its field; the defaults are
// those of RunnerOptions{}).
MTHRL_API std::vector<KeySpec> runner_keys();
// The options from a validated runner section.
MTHRL_API RunnerOptions read_runner_options(const Settings& settings);

}  // namespace mthrl::runner
