#include "mthrl/runner/training.hpp"

#include <fmt/format.h>

#include <chrono>
#include <vector>

#include "mthrl/metrics/episode_log.hpp"
#include "progress_log.hpp"

namespace mthrl::runner {
namespace {

// The means of a validation, comma-separated in the order of metrics::csv_columns().
std::string mean_values(const metrics::SummaryStats& stats) {
  std::vector<double> means;
  for (metrics::Metric m : metrics::kEpisodeColumns) means.push_back(stats[m].mean);
  return fmt::format("{}", fmt::join(means, ","));
}

}  // namespace

std::vector<EpisodeResult> evaluate(Runner& runner, std::span<const std::uint64_t> seeds) {
  std::vector<EpisodeResult> results;
  results.reserve(seeds.size());
  for (std::uint64_t seed : seeds) results.push_back(runner.run_episode(seed, ActMode::kGreedy));
  return results;
}

void train(Runner& runner, const std::filesystem::path& run_dir,
           const TrainingCallbacks& callbacks) {
  const RunnerOptions& o = runner.options();
  std::filesystem::create_directories(run_dir);
  ProgressLog progress(run_dir / "progress.csv",
                       "episode,seed,total_steps,wall_s,decisions," + metrics::csv_columns());
  ProgressLog validation(run_dir / "eval.csv", "episode,episodes,wall_s," + metrics::csv_columns());
  std::vector<std::uint64_t> validation_seeds;
  for (int k = 0; k < o.eval_episodes; ++k) {
    validation_seeds.push_back(Runner::validation_seed(o.seed, k));
  }

  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::int64_t total_steps = 0;
  for (std::int64_t episode = 0; episode < o.episodes; ++episode) {
    const std::uint64_t seed = Runner::training_seed(o.seed, episode);
    const EpisodeResult r = runner.run_episode(seed, ActMode::kExplore);
    total_steps += r.metrics.steps;
    const double wall_s = wall();
    progress.add(fmt::format("{},{},{},{:.3f},{},{}", episode + 1, seed, total_steps, wall_s,
                             r.decisions, metrics::csv_values(r.metrics)),
                 r.losses);
    if (callbacks.on_episode)
      callbacks.on_episode({episode + 1, o.episodes, total_steps, wall_s, &r});

    const std::int64_t done = episode + 1;
    if (o.eval_every > 0 && done % o.eval_every == 0) {
      std::vector<metrics::EpisodeSummary> summaries;
      for (const EpisodeResult& v : evaluate(runner, validation_seeds)) {
        summaries.push_back(v.metrics);
      }
      const metrics::SummaryStats stats = metrics::summarize(summaries);
      validation.add(
          fmt::format("{},{},{:.3f},{}", done, summaries.size(), wall(), mean_values(stats)), {});
      if (callbacks.on_validation) callbacks.on_validation(done, stats);
    }
    if (o.checkpoint_every > 0 && done % o.checkpoint_every == 0)
      runner.save_model(run_dir / "model");
  }
  runner.save_model(run_dir / "model");
}

}  // namespace mthrl::runner
