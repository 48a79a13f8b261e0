#pragma once
// ActionValueQuery: Q(z, a) of a learner's critic for a batch of given actions at one state. The
// low-level safety correction (Eq. 10) searches the segment between the selected action a^l and
// the rule prior a^{l,r} for the action of highest Q^l.
//
//   if (auto* q = dynamic_cast<ActionValueQuery*>(low)) q->action_values(z, candidates, values);
//
// A query changes nothing in the learner (no random draw, no gradient), so it keeps runs
// reproducible.

#include <span>

#include "mthrl/export.hpp"

namespace mthrl {

class MTHRL_API ActionValueQuery {
 public:
  virtual ~ActionValueQuery();
  // values[i] = Q(observation, action i) for the n = values.size() actions stored row by row in
  // `actions` (n x action size, physical units as PolicyOutput::continuous). The learner's own
  // estimate: for twin critics, their minimum. Throws std::invalid_argument for sizes that do
  // not fit.
  virtual void action_values(std::span<const float> observation, std::span<const double> actions,
                             std::span<double> values) = 0;
};

}  // namespace mthrl
