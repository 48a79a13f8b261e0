#pragma once
// The two rules that close a high-level segment of Algorithm 1.

#include "mthrl/export.hpp"

namespace mthrl::runner {

// r_h of a segment (Eq. 2): the mean of its `steps` low-level rewards (their sum given), or
// `r_vio` when it ended in a violation. Throws std::invalid_argument for steps < 1.
MTHRL_API double segment_reward(double reward_sum, int steps, bool violation, double r_vio);

// beta (Eq. 11): the segment ends on a violation, after n_max low-level steps, on the safety
// module's termination C (Eq. 12), or when the episode ends (terminal or truncated).
struct SegmentEnd {
  bool violation = false;
  bool episode_over = false;
  bool safety_termination = false;  // C
  int steps = 0;                    // i: low-level steps so far in the segment
  int n_max = 1;
};
MTHRL_API bool segment_ends(const SegmentEnd& at);

}  // namespace mthrl::runner
