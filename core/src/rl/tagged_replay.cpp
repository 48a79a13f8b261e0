#include "mthrl/rl/tagged_replay.hpp"

#include <algorithm>
#include <stdexcept>

namespace mthrl::rl {

namespace {
constexpr std::int64_t kTagBase = std::int64_t{1} << 24;  // exact in a float32
}  // namespace

TaggedReplay::TaggedReplay(int observation_size, int action_size, std::int64_t capacity)
    : action_size_(action_size),
      buffer_(observation_size, action_size + 2, capacity),
      row_action_(static_cast<std::size_t>(action_size) + 2) {}

void TaggedReplay::add(const Transition& t, std::span<const float> unit_action,
                       std::int64_t sequence) {
  if (unit_action.size() != static_cast<std::size_t>(action_size_)) {
    throw std::invalid_argument("rl::TaggedReplay::add: wrong action size");
  }
  if (sequence < 0 || sequence >= kTagBase * kTagBase) {
    throw std::invalid_argument("rl::TaggedReplay::add: sequence number out of range");
  }
  std::copy(unit_action.begin(), unit_action.end(), row_action_.begin());
  row_action_[action_size_] = static_cast<float>(sequence / kTagBase);
  row_action_[action_size_ + 1] = static_cast<float>(sequence % kTagBase);
  buffer_.add(t.observation, -1, row_action_, t.reward, t.next_observation, t.terminated, t.steps);
}

void TaggedReplay::sample(int batch_size, Rng& rng, TaggedBatch& batch) const {
  buffer_.sample(batch_size, rng, batch.rows);
  batch.action = batch.rows.action.leftCols(action_size_);
  batch.sequence.resize(static_cast<std::size_t>(batch_size));
  for (int i = 0; i < batch_size; ++i) {
    batch.sequence[i] = static_cast<std::int64_t>(batch.rows.action(i, action_size_)) * kTagBase +
                        static_cast<std::int64_t>(batch.rows.action(i, action_size_ + 1));
  }
}

}  // namespace mthrl::rl
