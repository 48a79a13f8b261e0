#pragma once
// Experience: what an off-policy learner does with observed transitions. It counts them, turns
// them into n-step transitions (n = 1: unchanged), stores them in a replay buffer and samples
// batches from its own seeded stream; visit_state lists all of it.
//
//   rl::Experience experience(obs_size, action_size, capacity, n_step, gamma,
//                             rl::derive_seed(setup.seed, "replay"));
//   void observe(const Transition& t) override { experience.add(t, encode(t.action)); }
//   experience.sample(batch_size, batch);
//
// `action_values` is the learner's float encoding of t.action (P-AC: all K parameters,
// normalised; TD3: the action; DQN: nothing); t.action.option is stored as the option.

#include <cstdint>
#include <span>
#include <string>

#include "mthrl/export.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/n_step.hpp"
#include "mthrl/rl/replay_buffer.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::rl {

class MTHRL_API Experience {
 public:
  Experience(int observation_size, int action_size, std::int64_t capacity, int n_step, double gamma,
             std::uint64_t seed);

  // Throws std::invalid_argument for observations or action values of the wrong size.
  void add(const Transition& transition, std::span<const float> action_values);
  // Uniform over the stored transitions; std::logic_error when none is stored.
  void sample(int batch_size, ReplayBatch& batch);

  std::int64_t observed() const { return observed_; }  // transitions given to add()
  std::int64_t stored() const { return buffer_.size(); }
  const ReplayBuffer& buffer() const { return buffer_; }

  // State fields (rl/state_io.hpp): "replay", "n_step", the sampling stream "rng", "observed".
  void visit_state(StateVisitor& v);

 private:
  ReplayBuffer buffer_;
  NStep n_step_;
  Rng rng_;
  std::int64_t observed_ = 0;
  NStep::Item scratch_;
};

}  // namespace mthrl::rl
