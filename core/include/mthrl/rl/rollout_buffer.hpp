#pragma once
// On-policy rollout storage with generalised advantage estimation (GAE, Schulman et al. 2016),
// for PPO-style learners: fill it with one rollout, compute advantages once, train on minibatches
// of its rows for some epochs, clear it.
//
//   rl::RolloutBuffer rollout(obs_size, action_size, 8192);
//   rollout.add(s, u, log_prob, V(s), V(s'), r, terminated, truncated, steps);   // every step
//   if (rollout.full()) {
//     rollout.compute_gae(0.95, 0.95);
//     rollout.gather(indices_of_a_minibatch, batch);                              // many times
//     rollout.clear();
//   }
//
// GAE, for row t (d = terminated, e = terminated or truncated: the episode ends at t):
//
//   delta_t = r_t + gamma^n_t (1 - d_t) V(s'_t) - V(s_t)          n_t = steps
//   A_t     = delta_t + gamma^n_t lambda (1 - e_t) A_{t+1}        A_{T} = delta_{T} for the last
//   row R_t     = A_t + V(s_t)                                        (the value target)
//
// A time-limit truncation therefore bootstraps from V(s'_t) (it is not terminal) but stops the
// advantage sum, since row t+1 belongs to another episode; the last row of an unfinished rollout
// bootstraps from its V(s'_t) the same way. Computed in double precision, stored as float32.

#include <cstdint>
#include <span>
#include <string>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::rl {

// Rows of a rollout gathered for one minibatch.
struct MTHRL_API RolloutBatch {
  nn::Matrix observation;   // B x observation_size
  nn::Matrix action;        // B x action_size: the learner's encoding of the action taken
  nn::Matrix log_prob;      // B x 1: log pi_old(action | observation), at collection time
  nn::Matrix advantage;     // B x 1: A_t (not normalised)
  nn::Matrix value_target;  // B x 1: R_t = A_t + V(s_t)

  int size() const { return static_cast<int>(log_prob.rows()); }
};

class MTHRL_API RolloutBuffer {
 public:
  // Throws std::invalid_argument unless every size is >= 1.
  RolloutBuffer(int observation_size, int action_size, int capacity);

  // Appends one step. Throws std::invalid_argument for spans of the wrong size or steps < 1,
  // std::logic_error when full.
  void add(std::span<const float> observation, std::span<const float> action, double log_prob,
           double value, double next_value, double reward, bool terminated, bool truncated,
           int steps);

  // Fills the advantages and value targets of the rows stored so far (see the header comment).
  void compute_gae(double gamma, double lambda);

  // Copies the rows `rows` (each in [0, size())) into `batch`, resized to rows.size().
  void gather(std::span<const int> rows, RolloutBatch& batch) const;

  void clear() { size_ = 0; }
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(observation_.rows()); }
  bool full() const { return size_ == capacity(); }
  int observation_size() const { return static_cast<int>(observation_.cols()); }
  int action_size() const { return static_cast<int>(action_.cols()); }

  // A_t and R_t of row t, valid after compute_gae().
  float advantage(int row) const { return scalars_(row, kAdvantage); }
  float value_target(int row) const { return scalars_(row, kReturn); }

  // State fields (rl/state_io.hpp): "capacity" (a state of another capacity does not load),
  // and the filled rows of "observation", "action" and "scalars" (as many of each).
  void visit_state(StateVisitor& v);

 private:
  // Columns of scalars_.
  enum Column {
    kLogProb,
    kValue,
    kNextValue,
    kReward,
    kTerminated,
    kTruncated,
    kSteps,
    kAdvantage,
    kReturn,
    kColumns
  };

  nn::Matrix observation_;
  nn::Matrix action_;
  nn::Matrix scalars_;
  int size_ = 0;
};

}  // namespace mthrl::rl
