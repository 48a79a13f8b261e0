#pragma once
// The options and config keys every replay-based learner shares (dqn, pac, td3, sac): the
// discount, the batch, the replay's size, when to train and how to sync the target networks.
// A learner's options hold one ReplayOptions with its own defaults and include replay_keys()
// in their key table:
//
//   struct Options { rl::ReplayOptions replay = {.gamma = 0.95, .batch_size = 128}; ... };
//   table.include(&Options::replay, rl::replay_keys());
//
// Keys: gamma, batch_size, buffer_size; train.* (train_cadence.hpp); target.* (target_sync.hpp).
// Their defaults are those of Options{}.replay.

#include <cstdint>
#include <vector>

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"
#include "mthrl/rl/target_sync.hpp"
#include "mthrl/rl/train_cadence.hpp"

namespace mthrl::rl {

struct ReplayOptions {
  double gamma = 0.99;                 // discount per unit of Transition::steps
  int batch_size = 256;                // transitions per gradient step
  std::int64_t buffer_size = 100'000;  // replay capacity in transitions, preallocated
  TrainCadence train = {.start = 1000, .every = 1, .gradient_steps = 1};
  TargetSync target = {.mode = TargetMode::kPolyak, .tau = 0.005};
};

// Typical values for a high level on highway driving (docs/algorithms.md: gamma
// 0.9-0.95, batch 128-256, buffer 20k-40k, tau 0.005), the defaults of dqn and pac: a 500-step
// warm-up, Polyak averaging, or a hard copy every 1000 updates when `target.update: hard`.
inline const ReplayOptions kHighLevelReplay = {
    .gamma = 0.95,
    .batch_size = 128,
    .buffer_size = 40'000,
    .train = {.start = 500, .every = 1, .gradient_steps = 1},
    .target = {.mode = TargetMode::kPolyak, .tau = 0.005, .period = 1000}};

MTHRL_API const KeyTable<ReplayOptions>& replay_keys();

}  // namespace mthrl::rl
