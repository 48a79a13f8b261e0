#include "mthrl/runner/training.hpp"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <vector>

#include "crash_point.hpp"
#include "mthrl/metrics/episode_log.hpp"
#include "mthrl/runner/checkpoint.hpp"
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

TrainingEnd train(Runner& runner, const std::filesystem::path& run_dir,
                  const TrainingCallbacks& callbacks, const TrainingOptions& options) {
  const RunnerOptions& o = runner.options();
  std::filesystem::create_directories(run_dir);
  const std::filesystem::path checkpoints = run_dir / "checkpoints";
  TrainingPosition at;
  if (options.resume) {
    at = load_latest_checkpoint(runner, options.config_hash, checkpoints, callbacks.notice)
             .value_or(TrainingPosition{});
  }
  ProgressLog progress(run_dir / "progress.csv",
                       "episode,seed,total_steps,wall_s,decisions," + metrics::csv_columns(),
                       at.progress_rows);
  ProgressLog validation(run_dir / "eval.csv", "episode,episodes,wall_s," + metrics::csv_columns(),
                         at.eval_rows);
  std::vector<std::uint64_t> validation_seeds;
  for (int k = 0; k < o.eval_episodes; ++k) {
    validation_seeds.push_back(Runner::validation_seed(o.seed, k));
  }

  // Wall time of the training so far, across resumes.
  const auto start = std::chrono::steady_clock::now();
  const double wall_before = at.wall_s;
  const auto wall = [&] {
    return wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (std::int64_t episode = at.episode; episode < o.episodes; ++episode) {
    const std::uint64_t seed = Runner::training_seed(o.seed, episode);
    const EpisodeResult r = runner.run_episode(seed, ActMode::kExplore);
    at.total_steps += r.metrics.steps;
    const double wall_s = wall();
    progress.add(fmt::format("{},{},{},{:.3f},{},{}", episode + 1, seed, at.total_steps, wall_s,
                             r.decisions, metrics::csv_values(r.metrics)),
                 r.losses);
    const std::int64_t done = episode + 1;
    if (crash_requested(fmt::format("episode:{}", done))) crash_now();
    if (crash_requested(fmt::format("sigterm:{}", done))) std::raise(SIGTERM);
    if (callbacks.on_episode) callbacks.on_episode({done, o.episodes, at.total_steps, wall_s, &r});

    if (o.eval_every > 0 && done % o.eval_every == 0) {
      std::vector<metrics::EpisodeSummary> summaries;
      for (const EpisodeResult& v : evaluate(runner, validation_seeds)) {
        summaries.push_back(v.metrics);
      }
      const metrics::SummaryStats stats = metrics::summarize(summaries);
      validation.add(
          fmt::format("{},{},{:.3f},{}", done, summaries.size(), wall(), mean_values(stats)), {});
      ++at.eval_rows;
      if (callbacks.on_validation) callbacks.on_validation(done, stats);
    }
    const bool stop = callbacks.stop_requested && callbacks.stop_requested();
    if (stop || (o.checkpoint_every > 0 && done % o.checkpoint_every == 0)) {
      at.episode = at.progress_rows = done;
      at.wall_s = wall();
      // The rows the checkpoint covers reach the disk first.
      progress.sync();
      validation.sync();
      write_checkpoint(runner, at, options.config_hash, checkpoints);
      runner.save_model(run_dir / "model");
    }
    if (stop) return TrainingEnd::kStopped;
  }
  runner.save_model(run_dir / "model");
  return TrainingEnd::kFinished;
}

}  // namespace mthrl::runner
