#include "mthrl/rl/rollout_buffer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mthrl::rl {

RolloutBuffer::RolloutBuffer(int observation_size, int action_size, int capacity) {
  if (observation_size < 1 || action_size < 1 || capacity < 1) {
    throw std::invalid_argument(
        fmt::format("rollout buffer: sizes must be >= 1, got observation {}, action {}, "
                    "capacity {}",
                    observation_size, action_size, capacity));
  }
  observation_ = nn::Matrix::Zero(capacity, observation_size);
  action_ = nn::Matrix::Zero(capacity, action_size);
  scalars_ = nn::Matrix::Zero(capacity, kColumns);
}

void RolloutBuffer::add(std::span<const float> observation, std::span<const float> action,
                        double log_prob, double value, double next_value, double reward,
                        bool terminated, bool truncated, int steps) {
  if (std::ssize(observation) != observation_size() || std::ssize(action) != action_size() ||
      steps < 1) {
    throw std::invalid_argument(fmt::format(
        "rollout buffer: observation {} (expected {}), action {} (expected {}), steps {}",
        observation.size(), observation_size(), action.size(), action_size(), steps));
  }
  if (full()) throw std::logic_error("rollout buffer: add() to a full buffer");
  std::copy(observation.begin(), observation.end(), observation_.row(size_).data());
  std::copy(action.begin(), action.end(), action_.row(size_).data());
  auto row = scalars_.row(size_);
  row(kLogProb) = static_cast<float>(log_prob);
  row(kValue) = static_cast<float>(value);
  row(kNextValue) = static_cast<float>(next_value);
  row(kReward) = static_cast<float>(reward);
  row(kTerminated) = terminated ? 1.0f : 0.0f;
  row(kTruncated) = truncated ? 1.0f : 0.0f;
  row(kSteps) = static_cast<float>(steps);
  row(kAdvantage) = row(kReturn) = 0.0f;
  ++size_;
}

void RolloutBuffer::compute_gae(double gamma, double lambda) {
  double next_advantage = 0;  // A_{t+1}; unused for the last row (its factor is dropped below)
  for (int t = size_ - 1; t >= 0; --t) {
    auto row = scalars_.row(t);
    const bool terminated = row(kTerminated) != 0, ended = terminated || row(kTruncated) != 0;
    const double discount = std::pow(gamma, static_cast<double>(row(kSteps)));
    const double value = row(kValue);
    const double bootstrap = terminated ? 0.0 : discount * static_cast<double>(row(kNextValue));
    const double delta = static_cast<double>(row(kReward)) + bootstrap - value;
    const bool last = t == size_ - 1;
    const double advantage = delta + (ended || last ? 0.0 : discount * lambda * next_advantage);
    row(kAdvantage) = static_cast<float>(advantage);
    row(kReturn) = static_cast<float>(advantage + value);
    next_advantage = advantage;
  }
}

void RolloutBuffer::gather(std::span<const int> rows, RolloutBatch& batch) const {
  const auto n = static_cast<Eigen::Index>(rows.size());
  batch.observation.resize(n, observation_.cols());
  batch.action.resize(n, action_.cols());
  batch.log_prob.resize(n, 1);
  batch.advantage.resize(n, 1);
  batch.value_target.resize(n, 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int t = rows[static_cast<std::size_t>(i)];
    if (t < 0 || t >= size_) {
      throw std::out_of_range(fmt::format("rollout buffer: row {} of {}", t, size_));
    }
    batch.observation.row(i) = observation_.row(t);
    batch.action.row(i) = action_.row(t);
    batch.log_prob(i, 0) = scalars_(t, kLogProb);
    batch.advantage(i, 0) = scalars_(t, kAdvantage);
    batch.value_target(i, 0) = scalars_(t, kReturn);
  }
}

void RolloutBuffer::visit_state(StateVisitor& v) {
  v.constant("capacity", capacity());
  v.rows("observation", observation_, size_);
  v.rows("action", action_, size_);
  v.rows("scalars", scalars_, size_);
}

}  // namespace mthrl::rl
