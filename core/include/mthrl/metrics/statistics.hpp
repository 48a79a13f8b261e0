#pragma once
// Mean and standard deviation of the metrics over episodes, and over the seeds of a sweep.
//
//   const metrics::SummaryStats s = metrics::summarize(episodes);   // one method, one seed
//   s[metrics::Metric::kTR].mean, s[metrics::Metric::kTR].std
//
//   const metrics::PooledSummary p = metrics::pool_seeds(per_seed);  // one vector per seed
//   p.pooled[m]      mean(std) over every episode of every seed
//   p.seed_means[m]  mean of the per-seed means, and their spread (std over seeds)
//
// Every std here is the population standard deviation, sqrt(sum (x - mean)^2 / n), NumPy's
// np.std default (the authors' prototype is Python): a single value has std 0, never NaN.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/metrics/episode_summary.hpp"

namespace mthrl::metrics {

struct MeanStd {
  double mean = 0;
  double std = 0;  // population standard deviation
  std::int64_t count = 0;
};

// Throws std::invalid_argument for no values.
MTHRL_API MeanStd mean_std(std::span<const double> values);

// MeanStd of every column over a set of episodes (or of per-seed means).
struct SummaryStats {
  std::array<MeanStd, kMetricCount> columns = {};

  const MeanStd& operator[](Metric m) const { return columns[static_cast<int>(m)]; }
  std::int64_t count() const { return columns[0].count; }
};

// Throws std::invalid_argument for no episodes.
MTHRL_API SummaryStats summarize(std::span<const EpisodeSummary> episodes);

struct PooledSummary {
  SummaryStats pooled;      // over all episodes of all seeds together
  SummaryStats seed_means;  // over the seeds' means: their mean, and their std (the seed spread)
};

// per_seed holds one group of episodes per seed. Throws std::invalid_argument for no group or an
// empty group (naming its index).
MTHRL_API PooledSummary pool_seeds(std::span<const std::vector<EpisodeSummary>> per_seed);

}  // namespace mthrl::metrics
