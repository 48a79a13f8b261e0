#include "mthrl/rl/running_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mthrl::rl {

RunningMeanStd::RunningMeanStd(int size, double eps)
    : eps_(eps), mean_(size, 0.0), m2_(size, 0.0), batch_mean_(size), batch_m2_(size) {
  if (size < 1) throw std::invalid_argument("rl::RunningMeanStd: size must be >= 1");
}

void RunningMeanStd::update(std::span<const float> sample) {
  if (sample.size() != mean_.size()) {
    throw std::invalid_argument("rl::RunningMeanStd::update: sample of the wrong size");
  }
  for (std::size_t j = 0; j < mean_.size(); ++j) batch_mean_[j] = sample[j];
  std::fill(batch_m2_.begin(), batch_m2_.end(), 0.0);
  merge(1, batch_mean_, batch_m2_);
}

void RunningMeanStd::update_batch(nn::ConstMatrixRef<float> rows) {
  if (rows.cols() != size()) {
    throw std::invalid_argument("rl::RunningMeanStd::update_batch: rows of the wrong width");
  }
  if (rows.rows() == 0) return;
  const double n = static_cast<double>(rows.rows());
  for (int j = 0; j < size(); ++j) {
    double sum = 0;
    for (Eigen::Index i = 0; i < rows.rows(); ++i) sum += rows(i, j);
    const double mean = sum / n;
    double m2 = 0;
    for (Eigen::Index i = 0; i < rows.rows(); ++i) m2 += (rows(i, j) - mean) * (rows(i, j) - mean);
    batch_mean_[j] = mean;
    batch_m2_[j] = m2;
  }
  merge(rows.rows(), batch_mean_, batch_m2_);
}

// Chan, Golub & LeVeque's pairwise combination of (count, mean, M2).
void RunningMeanStd::merge(std::int64_t count, std::span<const double> mean,
                           std::span<const double> m2) {
  const double na = static_cast<double>(count_), nb = static_cast<double>(count);
  const double n = na + nb;
  for (std::size_t j = 0; j < mean_.size(); ++j) {
    const double delta = mean[j] - mean_[j];
    mean_[j] += delta * nb / n;
    m2_[j] += m2[j] + delta * delta * na * nb / n;
  }
  count_ += count;
}

std::vector<double> RunningMeanStd::variance() const {
  std::vector<double> v(mean_.size(), 0.0);
  if (count_ == 0) return v;
  for (std::size_t j = 0; j < v.size(); ++j) v[j] = m2_[j] / static_cast<double>(count_);
  return v;
}

void RunningMeanStd::normalize(std::span<const float> x, std::span<float> out,
                               double clip_at) const {
  if (x.size() != mean_.size() || out.size() != mean_.size()) {
    throw std::invalid_argument("rl::RunningMeanStd::normalize: spans of the wrong size");
  }
  const double n = count_ > 0 ? static_cast<double>(count_) : 1.0;
  for (std::size_t j = 0; j < mean_.size(); ++j) {
    double z = (x[j] - mean_[j]) / std::sqrt(m2_[j] / n + eps_);
    if (clip_at > 0) z = std::clamp(z, -clip_at, clip_at);
    out[j] = static_cast<float>(z);
  }
}

void RunningMeanStd::visit_state(StateVisitor& v) {
  v.integer("count", count_);
  v.values("mean", mean_);
  v.values("m2", m2_);
}

}  // namespace mthrl::rl
