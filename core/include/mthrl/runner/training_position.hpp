#pragma once
// TrainingPosition: what a checkpoint (runner/checkpoint.hpp) records of the training loop.

#include <cstdint>

namespace mthrl::runner {

// Where a training run stands, and what of its logs that covers: at the end of an episode, or in
// the middle of the next one (the runner then holds it: Runner::in_episode()).
struct TrainingPosition {
  std::int64_t episode = 0;  // training episodes done
  std::int64_t total_steps = 0;
  double wall_s = 0;               // training wall time so far
  std::int64_t progress_rows = 0;  // rows of progress.csv written (one per episode)
  std::int64_t eval_rows = 0;      // rows of eval.csv written
  // The validation with the highest mean TR so far, whose model model-best/ holds
  // (runner/training.hpp); episode 0: no validation yet.
  std::int64_t best_episode = 0;
  double best_tr = 0;
};

}  // namespace mthrl::runner
