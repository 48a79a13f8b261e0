#include "mthrl/rl/experience.hpp"

#include <algorithm>
#include <stdexcept>

namespace mthrl::rl {

Experience::Experience(int observation_size, int action_size, std::int64_t capacity, int n_step,
                       double gamma, std::uint64_t seed)
    : buffer_(observation_size, action_size, capacity),
      n_step_(n_step, gamma, observation_size, action_size),
      rng_(seed) {}

void Experience::add(const Transition& t, std::span<const float> action_values) {
  const auto obs = static_cast<std::size_t>(buffer_.observation_size());
  if (t.observation.size() != obs || t.next_observation.size() != obs ||
      action_values.size() != static_cast<std::size_t>(buffer_.action_size())) {
    throw std::invalid_argument("rl::Experience::add: observation or action of the wrong size");
  }
  scratch_.observation.assign(t.observation.begin(), t.observation.end());
  scratch_.option = t.action.option;
  scratch_.action.assign(action_values.begin(), action_values.end());
  scratch_.reward = t.reward;
  scratch_.next_observation.assign(t.next_observation.begin(), t.next_observation.end());
  scratch_.terminated = t.terminated;
  scratch_.truncated = t.truncated;
  scratch_.steps = t.steps;
  n_step_.push(scratch_, [this](const NStep::Item& item) {
    buffer_.add(item.observation, item.option, item.action, item.reward, item.next_observation,
                item.terminated, item.steps);
  });
  ++observed_;
}

void Experience::sample(int batch_size, ReplayBatch& batch) {
  buffer_.sample(batch_size, rng_, batch);
}

void Experience::visit_state(StateVisitor& v) {
  v.object("replay", buffer_);
  v.object("n_step", n_step_);
  v.rng("rng", rng_);
  v.integer("observed", observed_);
}

}  // namespace mthrl::rl
