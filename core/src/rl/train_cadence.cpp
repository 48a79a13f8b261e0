#include "mthrl/rl/train_cadence.hpp"

#include <algorithm>

namespace mthrl::rl {

int TrainCadence::due(std::int64_t observed, std::int64_t stored, std::int64_t batch_size) const {
  if (stored < std::max(start, batch_size) || observed % every != 0) return 0;
  return gradient_steps;
}

const KeyTable<TrainCadence>& train_cadence_keys() {
  static const KeyTable<TrainCadence> table = {
      KeySpec::integer("start", &TrainCadence::start)
          .at_least(0)
          .doc("transitions stored before the first gradient step (warm-up)"),
      KeySpec::integer("every", &TrainCadence::every)
          .at_least(1)
          .doc("observed transitions between training rounds"),
      KeySpec::integer("gradient_steps", &TrainCadence::gradient_steps)
          .in_range(1, 1000)
          .doc("gradient steps per training round"),
  };
  return table;
}

}  // namespace mthrl::rl
