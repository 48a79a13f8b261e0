#include "mthrl/rl/train_cadence.hpp"

#include <algorithm>

namespace mthrl::rl {

int TrainCadence::due(std::int64_t observed, std::int64_t stored, std::int64_t batch_size) const {
  if (stored < std::max(start, batch_size) || observed % every != 0) return 0;
  return gradient_steps;
}

std::vector<KeySpec> train_cadence_keys(const TrainCadence& d) {
  return {
      KeySpec::integer("train.start", d.start)
          .at_least(0)
          .doc("transitions stored before the first gradient step (warm-up)"),
      KeySpec::integer("train.every", d.every)
          .at_least(1)
          .doc("observed transitions between training rounds"),
      KeySpec::integer("train.gradient_steps", d.gradient_steps)
          .in_range(1, 1000)
          .doc("gradient steps per training round"),
  };
}

TrainCadence read_train_cadence(const Settings& s) {
  TrainCadence out;
  out.start = s.integer("train.start");
  out.every = s.integer("train.every");
  out.gradient_steps = static_cast<int>(s.integer("train.gradient_steps"));
  return out;
}

}  // namespace mthrl::rl
