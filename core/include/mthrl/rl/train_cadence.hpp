#pragma once
// How many gradient steps an off-policy learner takes after each observed transition.
//
//   rl::TrainCadence cadence = rl::read_train_cadence(settings);
//   int n = cadence.due(observed, buffer.size());   // in update(), after observe()
//
// Training starts once the buffer holds `start` transitions (and at least one batch), then takes
// `gradient_steps` steps every `every` observed transitions.
// Keys (train_cadence_keys): "train.start", "train.every", "train.gradient_steps".

#include <cstdint>
#include <vector>

#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/settings.hpp"
#include "mthrl/export.hpp"

namespace mthrl::rl {

struct MTHRL_API TrainCadence {
  std::int64_t start = 1000;
  std::int64_t every = 1;
  int gradient_steps = 1;

  // Gradient steps due after the `observed`-th transition (counting from 1) with `stored`
  // transitions in the buffer and batches of `batch_size`.
  int due(std::int64_t observed, std::int64_t stored, std::int64_t batch_size) const;
};

MTHRL_API std::vector<KeySpec> train_cadence_keys(const TrainCadence& defaults);
MTHRL_API TrainCadence read_train_cadence(const Settings& settings);

}  // namespace mthrl::rl
