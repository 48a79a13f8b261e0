#pragma once
// The pluggable bootstrap target of the low-level learners (td3, sac).
//
// A learner's critic target for a sampled batch is, row by row,
//
//   y = r + gamma^steps (1 - terminated) V(z')
//
// with V(z') its own next-state value (TD3: min_i Q_i'(z', a~), SAC: min_i Q_i'(z', a') -
// alpha log pi(a'|z')). A hierarchical runner needs to change that (the paper's Eq. 7/15, DAC's
// U(s', o)): where the high level terminated at s', the next low-level state is z' = (s', G')
// with G' the guidance of the high-level TARGET policy at s', not the guidance stored with the
// transition; Skill-Critic mixes in the high level's value, (1 - beta) Q_low' + beta Q_high'.
// BootstrapHook offers both seams:
//
//   1. rewrite_next_observation(batch, z')   before the learner evaluates V: edit rows of z'
//      (e.g. replace the guidance part of the rows whose transition ended a high-level step);
//   2. rewrite_next_value(batch, z', V)      after: edit or replace V (B x 1).
//
// `batch.transitions` identifies the rows: transition k is the k-th one the learner was given
// through observe() since setup (0 first; the count survives save/load). The runner records its
// own side data per transition (beta, the state it needs to rebuild G', ...) in a ring indexed by
// that number and looks the rows up there. Either function may be empty. The hook must be
// deterministic for runs to be reproducible; it is not part of the saved state, so install it
// again after load_state().
//
//   if (auto* t = dynamic_cast<BootstrapTarget*>(low_policy)) t->set_bootstrap_hook(hook);

#include <cstdint>
#include <functional>
#include <span>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"

namespace mthrl {

struct BootstrapBatch {
  std::span<const std::int64_t> transitions;  // observe() sequence number of each row
  const nn::Matrix& reward;                   // B x 1
  const nn::Matrix& terminated;               // B x 1: 1 = no bootstrap
  const nn::Matrix& steps;                    // B x 1: low-level steps of each transition
};

struct BootstrapHook {
  std::function<void(const BootstrapBatch& batch, nn::Matrix& next_observation)>
      rewrite_next_observation;
  std::function<void(const BootstrapBatch& batch, const nn::Matrix& next_observation,
                     nn::Matrix& next_value)>
      rewrite_next_value;
};

// Implemented by the learners whose target can be replaced.
class MTHRL_API BootstrapTarget {
 public:
  virtual ~BootstrapTarget();
  virtual void set_bootstrap_hook(BootstrapHook hook) = 0;
  // How many of the latest transitions a batch can draw from (the replay capacity): a hook's
  // side data for older transitions is never asked for, so a ring of this size holds it all.
  virtual std::int64_t replay_capacity() const = 0;
};

}  // namespace mthrl
