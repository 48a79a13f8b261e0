#pragma once
// A ReplayBuffer whose rows also carry the sequence number of their transition (the k-th given
// to observe()), so that a BootstrapHook (mthrl/bootstrap_target.hpp) can tell which transitions a
// batch holds. The number rides in two extra float32 action columns, its high and low 24 bits,
// exact for the first 2^48 transitions.
//
//   rl::TaggedReplay replay(obs_size, action_size, capacity);
//   replay.add(transition, unit_action, observed++);
//   replay.sample(256, rng, batch);   // batch.action is B x action_size, batch.sequence B

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/replay_buffer.hpp"

namespace mthrl::rl {

struct MTHRL_API TaggedBatch {
  ReplayBatch rows;                    // rows.action holds the two tag columns too
  nn::Matrix action;                   // B x action_size
  std::vector<std::int64_t> sequence;  // B
};

class MTHRL_API TaggedReplay {
 public:
  TaggedReplay(int observation_size, int action_size, std::int64_t capacity);

  // Stores the transition's observations, reward, terminated flag and steps with `unit_action`
  // in place of its action (the learner's own representation of it).
  void add(const Transition& transition, std::span<const float> unit_action, std::int64_t sequence);
  void sample(int batch_size, Rng& rng, TaggedBatch& batch) const;

  std::int64_t size() const { return buffer_.size(); }
  void visit_state(StateVisitor& v) { buffer_.visit_state(v); }  // the buffer's fields

 private:
  int action_size_;
  ReplayBuffer buffer_;
  std::vector<float> row_action_;  // scratch: action | tag
};

}  // namespace mthrl::rl
