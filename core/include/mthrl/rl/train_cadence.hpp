#pragma once
// How many gradient steps an off-policy learner takes after each observed transition.
//
//   int n = options.replay.train.due(observed, buffer.size(), batch);  // in update()
//
// Training starts once the buffer holds `start` transitions (and at least one batch), then takes
// `gradient_steps` steps every `every` observed transitions.
// Keys (train_cadence_keys, included as "train" by replay_keys): start, every, gradient_steps.

#include <cstdint>
#include <vector>

#include "mthrl/config/key_table.hpp"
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

MTHRL_API const KeyTable<TrainCadence>& train_cadence_keys();

}  // namespace mthrl::rl
