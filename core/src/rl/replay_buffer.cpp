#include "mthrl/rl/replay_buffer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mthrl::rl {

namespace {

constexpr int kScalarColumns = 4;  // reward, terminated, steps, option

void require_size(const char* what, std::size_t got, int expected) {
  if (got != static_cast<std::size_t>(expected)) {
    throw std::invalid_argument(
        fmt::format("rl::ReplayBuffer::add: {} has {} values, expected {}", what, got, expected));
  }
}

}  // namespace

void ReplayBatch::bootstrap_discount(double gamma, nn::Matrix& out) const {
  out.resize(reward.rows(), 1);
  for (Eigen::Index i = 0; i < reward.rows(); ++i) {
    out(i, 0) = static_cast<float>((1.0 - terminated(i, 0)) * std::pow(gamma, steps(i, 0)));
  }
}

ReplayBuffer::ReplayBuffer(int observation_size, int action_size, std::int64_t capacity)
    : observation_size_(observation_size), action_size_(action_size) {
  if (observation_size < 1 || action_size < 0 || capacity < 1) {
    throw std::invalid_argument(fmt::format(
        "rl::ReplayBuffer: need observation_size >= 1, action_size >= 0, capacity >= 1; got {}, "
        "{}, {}",
        observation_size, action_size, capacity));
  }
  rows_ = nn::Matrix::Zero(capacity, 2 * observation_size + action_size + kScalarColumns);
}

void ReplayBuffer::add(std::span<const float> observation, int option,
                       std::span<const float> action, double reward,
                       std::span<const float> next_observation, bool terminated, int steps) {
  require_size("observation", observation.size(), observation_size_);
  require_size("action", action.size(), action_size_);
  require_size("next_observation", next_observation.size(), observation_size_);
  if (steps < 1) throw std::invalid_argument("rl::ReplayBuffer::add: steps must be >= 1");
  float* row = rows_.row(next_).data();
  row = std::copy(observation.begin(), observation.end(), row);
  row = std::copy(action.begin(), action.end(), row);
  row = std::copy(next_observation.begin(), next_observation.end(), row);
  row[0] = static_cast<float>(reward);
  row[1] = terminated ? 1.0f : 0.0f;
  row[2] = static_cast<float>(steps);
  row[3] = static_cast<float>(option);
  next_ = (next_ + 1) % capacity();
  if (size_ < capacity()) ++size_;
}

void ReplayBuffer::sample(int batch_size, Rng& rng, ReplayBatch& batch) const {
  if (size_ == 0) throw std::logic_error("rl::ReplayBuffer::sample: the buffer is empty");
  const int o = observation_size_, a = action_size_;
  batch.observation.resize(batch_size, o);
  batch.action.resize(batch_size, a);
  batch.next_observation.resize(batch_size, o);
  batch.reward.resize(batch_size, 1);
  batch.terminated.resize(batch_size, 1);
  batch.steps.resize(batch_size, 1);
  batch.option.resize(batch_size);
  for (int i = 0; i < batch_size; ++i) {
    const auto row = rows_.row(static_cast<Eigen::Index>(rng.uniform_index(size_)));
    batch.observation.row(i) = row.segment(0, o);
    batch.action.row(i) = row.segment(o, a);
    batch.next_observation.row(i) = row.segment(o + a, o);
    const int s = 2 * o + a;
    batch.reward(i, 0) = row(s);
    batch.terminated(i, 0) = row(s + 1);
    batch.steps(i, 0) = row(s + 2);
    batch.option(i) = static_cast<int>(row(s + 3));
  }
}

void ReplayBuffer::visit_state(StateVisitor& v) {
  v.constant("capacity", capacity());
  v.rows("rows", rows_, size_);
  v.integer("next", next_, 0, capacity() - 1);
}

}  // namespace mthrl::rl
