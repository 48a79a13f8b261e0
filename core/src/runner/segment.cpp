#include "mthrl/runner/segment.hpp"

#include <stdexcept>

namespace mthrl::runner {

double segment_reward(double reward_sum, int steps, bool violation, double r_vio) {
  if (steps < 1) throw std::invalid_argument("runner: a segment has at least one step");
  return violation ? r_vio : reward_sum / steps;
}

bool segment_ends(const SegmentEnd& at) {
  return at.violation || at.episode_over || at.safety_termination || at.steps >= at.n_max;
}

}  // namespace mthrl::runner
