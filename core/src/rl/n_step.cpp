#include "mthrl/rl/n_step.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace mthrl::rl {

NStep::NStep(int n, double gamma, int observation_size, int action_size) : n_(n), gamma_(gamma) {
  if (n < 1 || !(gamma >= 0 && gamma <= 1)) {
    throw std::invalid_argument(
        fmt::format("rl::NStep: need n >= 1 and gamma in [0, 1], got {} and {}", n, gamma));
  }
  Item blank;
  blank.observation.assign(observation_size, 0.0f);
  blank.action.assign(action_size, 0.0f);
  blank.next_observation.assign(observation_size, 0.0f);
  ring_.assign(n, blank);
  out_ = blank;
}

void NStep::append(const Item& t) {
  const Item& shape = ring_.front();
  if (t.observation.size() != shape.observation.size() ||
      t.next_observation.size() != shape.observation.size() ||
      t.action.size() != shape.action.size() || t.steps < 1) {
    throw std::invalid_argument("rl::NStep::push: transition of the wrong shape or steps < 1");
  }
  ring_[(head_ + count_) % n_] = t;  // copy-assignment reuses the slot's buffers
  ++count_;
  episode_ended_ = t.terminated || t.truncated;
}

bool NStep::complete() const { return count_ > 0 && (count_ == n_ || episode_ended_); }

const NStep::Item& NStep::front() {
  const Item& first = at(0);
  const Item& last = at(count_ - 1);
  out_.observation = first.observation;
  out_.option = first.option;
  out_.action = first.action;
  out_.next_observation = last.next_observation;
  out_.terminated = last.terminated;
  out_.truncated = last.truncated;
  double discount = 1;
  out_.reward = 0;
  out_.steps = 0;
  for (int j = 0; j < count_; ++j) {
    out_.reward += discount * at(j).reward;
    discount *= std::pow(gamma_, at(j).steps);
    out_.steps += at(j).steps;
  }
  return out_;
}

void NStep::pop_front() {
  head_ = (head_ + 1) % n_;
  --count_;
  if (count_ == 0) episode_ended_ = false;
}

void NStep::visit_state(StateVisitor& v) {
  v.integer("head", head_, 0, n_ - 1);
  v.integer("count", count_, 0, n_ - 1);  // a full ring has been emitted
  v.flag("ended", episode_ended_);
  // Every slot, pending or not: each has a fixed shape, so no field depends on another.
  for (int i = 0; i < n_; ++i) {
    Item& t = ring_[static_cast<std::size_t>(i)];
    const std::string p = fmt::format("{}/", i);
    v.values(p + "observation", t.observation);
    v.integer(p + "option", t.option, -1);
    v.values(p + "action", t.action);
    v.real(p + "reward", t.reward);
    v.values(p + "next_observation", t.next_observation);
    v.flag(p + "terminated", t.terminated);
    v.flag(p + "truncated", t.truncated);
    v.integer(p + "steps", t.steps, 1);
  }
}

}  // namespace mthrl::rl
