#pragma once
// Running mean and variance of vectors (observation / reward normalisation), merged batch by
// batch with Chan et al.'s parallel update, in double precision.
//
//   rl::RunningMeanStd stats(obs_size);
//   stats.update(observation);                         // one sample (or update_batch(rows))
//   stats.normalize(observation, normalized, 10.0);    // (x - mean) / sqrt(var + eps), clipped

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::rl {

class MTHRL_API RunningMeanStd {
 public:
  // eps keeps the divisor away from 0 for constant features.
  explicit RunningMeanStd(int size, double eps = 1e-8);

  void update(std::span<const float> sample);
  void update_batch(nn::ConstMatrixRef<float> rows);  // B x size

  // out = clip((x - mean) / sqrt(var + eps), -clip_at, clip_at); clip_at <= 0: no clipping.
  void normalize(std::span<const float> x, std::span<float> out, double clip_at) const;

  int size() const { return static_cast<int>(mean_.size()); }
  std::int64_t count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  std::vector<double> variance() const;  // population variance; 0 before any sample

  // State fields (rl/state_io.hpp): "count", "mean", "m2".
  void visit_state(StateVisitor& v);

 private:
  void merge(std::int64_t count, std::span<const double> mean, std::span<const double> m2);

  double eps_;
  std::int64_t count_ = 0;
  std::vector<double> mean_;
  std::vector<double> m2_;                     // sum of squared deviations
  std::vector<double> batch_mean_, batch_m2_;  // scratch
};

}  // namespace mthrl::rl
