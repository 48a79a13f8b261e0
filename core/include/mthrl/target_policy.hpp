#pragma once
// TargetPolicy: the decisions of a learner's target networks, batched. A hierarchical runner
// needs them where the high level terminates (the paper's Eq. 7 and 15, DAC's U(s', o)): the
// low-level critic target at s' uses the guidance that the high-level TARGET policy pi^h_*
// picks there, and Skill-Critic mixes in its value Q^h_*(s', pi^h_*(s')).
//
//   if (auto* t = dynamic_cast<TargetPolicy*>(high)) t->target_decide(next_states, decisions);
//
// Decisions are deterministic (no exploration, no target smoothing noise) and change nothing in
// the learner, so calling them from inside another learner's update keeps runs reproducible.

#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"

namespace mthrl {

// One row per observation, in the units of the learner's PolicyOutput.
struct TargetDecisions {
  std::vector<int> option;  // the option picked (argmax of Q_*); -1 without a discrete part
  nn::Matrix params;        // B x P: hybrid, the parameters of ALL options (ParamLayout);
                            // continuous, the action mu_*(s); B x 0 for a discrete policy
  nn::Matrix value;         // B x 1: the target critic's value of that decision
};

class MTHRL_API TargetPolicy {
 public:
  virtual ~TargetPolicy();
  // Decisions at `observations` (B x observation_size) into `out`, reusing its storage.
  virtual void target_decide(const nn::Matrix& observations, TargetDecisions& out) = 0;
};

}  // namespace mthrl
