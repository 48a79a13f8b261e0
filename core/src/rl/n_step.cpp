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

void NStep::save_state(StateWriter& out, const std::string& prefix) const {
  out.add_int(prefix + "/count", count_);
  out.add_int(prefix + "/ended", episode_ended_ ? 1 : 0);
  for (int i = 0; i < count_; ++i) {
    const Item& t = at(i);
    const std::string p = fmt::format("{}/{}/", prefix, i);
    using Row = nn::ConstMatrixMap<float>;
    const auto row = [](const std::vector<float>& v) {
      return Row(v.data(), 1, static_cast<Eigen::Index>(v.size()));
    };
    out.archive().add_matrix<float>(p + "observation", row(t.observation));
    out.archive().add_matrix<float>(p + "action", row(t.action));
    out.archive().add_matrix<float>(p + "next_observation", row(t.next_observation));
    out.add_int(p + "option", t.option);
    out.add_real(p + "reward", t.reward);
    out.add_int(p + "flags", (t.terminated ? 1 : 0) | (t.truncated ? 2 : 0));
    out.add_int(p + "steps", t.steps);
  }
}

void NStep::load_state(const StateReader& in, const std::string& prefix) {
  const std::int64_t count = in.read_int(prefix + "/count");
  if (count < 0 || count >= n_) {
    throw nn::ArchiveError(in.archive().source(),
                           fmt::format("n-step '{}': {} pending for n = {}", prefix, count, n_));
  }
  head_ = 0;
  count_ = static_cast<int>(count);
  episode_ended_ = in.read_int(prefix + "/ended") != 0;
  nn::Matrix m;
  const auto read_row = [&](const std::string& name, std::vector<float>& v) {
    m.resize(1, static_cast<Eigen::Index>(v.size()));
    in.archive().read_matrix<float>(name, m);
    std::copy(m.data(), m.data() + m.size(), v.begin());
  };
  for (int i = 0; i < count_; ++i) {
    Item& t = ring_[i];
    const std::string p = fmt::format("{}/{}/", prefix, i);
    read_row(p + "observation", t.observation);
    read_row(p + "action", t.action);
    read_row(p + "next_observation", t.next_observation);
    t.option = static_cast<int>(in.read_int(p + "option"));
    t.reward = in.read_real(p + "reward");
    const std::int64_t flags = in.read_int(p + "flags");
    t.terminated = (flags & 1) != 0;
    t.truncated = (flags & 2) != 0;
    t.steps = static_cast<int>(in.read_int(p + "steps"));
  }
}

}  // namespace mthrl::rl
