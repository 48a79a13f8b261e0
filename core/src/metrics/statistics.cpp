#include "mthrl/metrics/statistics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace mthrl::metrics {

MeanStd mean_std(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("metrics: mean and std of no values");
  const double n = static_cast<double>(values.size());
  double sum = 0;
  for (double v : values) sum += v;
  const double mean = sum / n;
  // Two passes: the squared deviations from the mean, not sum x^2 - n mean^2, which cancels.
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return {.mean = mean,
          .std = std::sqrt(squares / n),
          .count = static_cast<std::int64_t>(values.size())};
}

SummaryStats summarize(std::span<const EpisodeSummary> episodes) {
  if (episodes.empty()) throw std::invalid_argument("metrics: statistics of no episodes");
  SummaryStats stats;
  std::vector<double> column(episodes.size());
  for (Metric m : kEpisodeColumns) {
    for (std::size_t i = 0; i < episodes.size(); ++i) column[i] = episodes[i].value(m);
    stats.columns[static_cast<int>(m)] = mean_std(column);
  }
  return stats;
}

PooledSummary pool_seeds(std::span<const std::vector<EpisodeSummary>> per_seed) {
  if (per_seed.empty()) throw std::invalid_argument("metrics: pooling no seeds");
  std::vector<EpisodeSummary> pooled;
  std::array<std::vector<double>, kMetricCount> seed_means;  // per column, one mean per seed
  for (std::size_t g = 0; g < per_seed.size(); ++g) {
    if (per_seed[g].empty()) {
      throw std::invalid_argument(fmt::format("metrics: seed group {} has no episodes", g));
    }
    pooled.insert(pooled.end(), per_seed[g].begin(), per_seed[g].end());
    const SummaryStats seed = summarize(per_seed[g]);
    for (int c = 0; c < kMetricCount; ++c) seed_means[c].push_back(seed.columns[c].mean);
  }
  PooledSummary out{.pooled = summarize(pooled), .seed_means = {}};
  for (int c = 0; c < kMetricCount; ++c) out.seed_means.columns[c] = mean_std(seed_means[c]);
  return out;
}

}  // namespace mthrl::metrics
