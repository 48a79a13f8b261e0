#pragma once
// n-step returns: turns consecutive transitions of one episode into transitions spanning up to
// n of them, ready for a replay buffer.
//
//   rl::NStep nstep(3, 0.95, obs_size, action_size);
//   nstep.push(step, [&](const rl::NStep::Item& t) { buffer.add(t.observation, ...); });
//
// For transitions 0..m-1 (m = n, or fewer at the end of an episode) starting at t:
//   reward = sum_j gamma^(s_0 + ... + s_{j-1}) r_j     (s_j = steps of transition j: semi-Markov)
//   next_observation, terminated, truncated = those of transition m-1;  steps = s_0 + ... + s_{m-1}
// so a learner bootstrapping with gamma^steps (1 - terminated) gets the n-step target. An episode
// end (terminated or truncated) emits every pending transition. With n = 1 every transition is
// emitted unchanged.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::rl {

class MTHRL_API NStep {
 public:
  struct Item {
    std::vector<float> observation;
    int option = -1;
    std::vector<float> action;
    double reward = 0;
    std::vector<float> next_observation;
    bool terminated = false;
    bool truncated = false;
    int steps = 1;
  };

  // Throws std::invalid_argument unless n >= 1 and gamma in [0, 1].
  NStep(int n, double gamma, int observation_size, int action_size);

  // Adds one transition (sizes as in the constructor, else std::invalid_argument) and calls
  // emit(const Item&) for each n-step transition that is now complete, oldest first.
  template <typename Emit>
  void push(const Item& transition, Emit&& emit) {
    append(transition);
    while (complete()) {
      emit(front());
      pop_front();
    }
  }

  int pending() const { return count_; }

  // State fields (rl/state_io.hpp): the ring's head, count and episode flag, and all n slots.
  void visit_state(StateVisitor& v);

 private:
  void append(const Item& transition);
  bool complete() const;  // the oldest pending transition has its n-step return
  const Item& front();    // the oldest as an n-step transition
  void pop_front();
  const Item& at(int i) const { return ring_[(head_ + i) % ring_.size()]; }

  int n_;
  double gamma_;
  std::vector<Item> ring_;  // n slots
  int head_ = 0;
  int count_ = 0;
  bool episode_ended_ = false;
  Item out_;
};

}  // namespace mthrl::rl
