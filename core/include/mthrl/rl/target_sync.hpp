#pragma once
// When and how a target network follows its online network.
//
//   rl::TargetSync sync = options.replay.target;   // or {.mode = kPolyak, .tau = 0.005}
//   ... after gradient update number u (1, 2, ...):
//   sync.after_update(u, q_target.parameters(), q.parameters());
//
//   kPolyak  every update: target = (1 - tau) target + tau online
//   kHard    every `period` updates: target = online
//
// Keys (target_sync_keys, included as "target" by replay_keys): update (polyak|hard), tau, period.

#include <cstdint>
#include <vector>

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"
#include "mthrl/nn/parameter.hpp"

namespace mthrl::rl {

enum class TargetMode { kPolyak, kHard };

struct MTHRL_API TargetSync {
  TargetMode mode = TargetMode::kPolyak;
  double tau = 0.005;
  std::int64_t period = 1000;

  // Returns true when the target changed.
  bool after_update(std::int64_t update, const nn::ParameterList<float>& target,
                    const nn::ParameterList<float>& online) const;
};

MTHRL_API const KeyTable<TargetSync>& target_sync_keys();

}  // namespace mthrl::rl
