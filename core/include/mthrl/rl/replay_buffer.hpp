#pragma once
// Uniform experience replay with a fixed capacity, preallocated, one float32 row per transition.
//
//   rl::ReplayBuffer buffer(obs_size, action_size, 40'000);
//   buffer.add(s, option, action, r, s_next, terminated, steps);   // overwrites the oldest when
//   full rl::ReplayBatch batch; buffer.sample(256, rng, batch);                     // uniform,
//   with replacement batch.bootstrap_discount(0.95, discount);           // gamma^steps (1 -
//   terminated), Bx1
//
// `option` is the discrete part (-1: none) and `action` the continuous values of the transition:
// P-AC stores the parameters of ALL K options there, TD3 its action, DQN nothing (size 0).
// `steps` is the duration of a semi-Markov transition in low-level steps (1 for ordinary ones).
// No allocation after construction, except the first sample() into a batch of a new size.

#include <cstdint>
#include <span>
#include <string>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::rl {

// B sampled transitions, one per row.
struct MTHRL_API ReplayBatch {
  nn::Matrix observation;       // B x observation_size
  nn::Matrix action;            // B x action_size
  nn::Matrix next_observation;  // B x observation_size
  nn::Matrix reward;            // B x 1
  nn::Matrix terminated;        // B x 1: 1 for a terminal transition (no bootstrap), else 0
  nn::Matrix steps;             // B x 1
  nn::Indices option;           // B

  int size() const { return static_cast<int>(reward.rows()); }
  // out(i) = gamma^steps(i) (1 - terminated(i)): the factor of the bootstrap term.
  void bootstrap_discount(double gamma, nn::Matrix& out) const;
};

class MTHRL_API ReplayBuffer {
 public:
  // Throws std::invalid_argument unless observation_size >= 1, action_size >= 0, capacity >= 1.
  ReplayBuffer(int observation_size, int action_size, std::int64_t capacity);

  // Throws std::invalid_argument for spans of the wrong size or steps < 1.
  void add(std::span<const float> observation, int option, std::span<const float> action,
           double reward, std::span<const float> next_observation, bool terminated, int steps);

  // batch_size rows drawn uniformly with replacement. Throws std::logic_error when empty.
  void sample(int batch_size, Rng& rng, ReplayBatch& batch) const;

  std::int64_t size() const { return size_; }
  std::int64_t capacity() const { return static_cast<std::int64_t>(rows_.rows()); }
  int observation_size() const { return observation_size_; }
  int action_size() const { return action_size_; }

  // State fields (rl/state_io.hpp): "capacity" (a state of another capacity does not load),
  // "rows" (the filled rows, whose count is the size) and "next".
  void visit_state(StateVisitor& v);

 private:
  int observation_size_;
  int action_size_;
  // Columns: observation | action | next observation | reward | terminated | steps | option.
  nn::Matrix rows_;
  std::int64_t size_ = 0;
  std::int64_t next_ = 0;  // the row the next add() writes
};

}  // namespace mthrl::rl
