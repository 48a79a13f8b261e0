#include "mthrl/runner/training.hpp"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <vector>

#include "crash_point.hpp"
#include "mthrl/io/atomic_file.hpp"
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

// RUN_DIR/model-best/ for the validation after `episode` with mean TR `tr`: written beside it in
// full, then swapped in, so that it never holds the two levels of different validations.
void save_best_model(const Runner& runner, const std::filesystem::path& run_dir,
                     std::int64_t episode, double tr) {
  const std::filesystem::path best = run_dir / "model-best", next = run_dir / "model-best.new";
  std::filesystem::remove_all(next);
  runner.save_model(next);
  write_file_atomically(next / "validation.yaml",
                        fmt::format("episode: {}\nTR: {}\n", episode, tr));
  std::filesystem::remove_all(best);
  if (crash_requested(fmt::format("best-model:{}", episode))) crash_now();
  std::filesystem::rename(next, best);
}

}  // namespace

std::vector<EpisodeResult> evaluate(Runner& runner, std::span<const std::uint64_t> seeds) {
  std::vector<EpisodeResult> results;
  results.reserve(seeds.size());
  for (std::uint64_t seed : seeds) results.push_back(runner.run_episode(seed, ActMode::kGreedy));
  return results;
}

TrainingOutcome train(Runner& runner, const std::filesystem::path& run_dir,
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
  const auto stopping = [&] { return callbacks.stop_requested && callbacks.stop_requested(); };
  // A checkpoint after `done` episodes, or in the middle of the next when the runner is in one.
  const auto checkpoint = [&](std::int64_t done) {
    at.episode = at.progress_rows = done;
    at.wall_s = wall();
    // The rows the checkpoint covers reach the disk first.
    progress.sync();
    validation.sync();
    write_checkpoint(runner, at, options.config_hash, checkpoints);
    runner.save_model(run_dir / "model");
  };
  // The validation after `done` episodes; false when a stop cut it short (nothing logged: a
  // resume runs it again, and greedy episodes change nothing that training reads).
  const auto validate = [&](std::int64_t done) {
    std::vector<metrics::EpisodeSummary> summaries;
    for (const std::uint64_t seed : validation_seeds) {
      if (stopping()) return false;
      summaries.push_back(runner.run_episode(seed, ActMode::kGreedy).metrics);
    }
    const metrics::SummaryStats stats = metrics::summarize(summaries);
    const double tr = stats[metrics::Metric::kTR].mean;
    if (at.best_episode == 0 || tr > at.best_tr) {
      save_best_model(runner, run_dir, done, tr);
      at.best_episode = done;
      at.best_tr = tr;
    }
    validation.add(
        fmt::format("{},{},{:.3f},{}", done, summaries.size(), wall(), mean_values(stats)), {});
    ++at.eval_rows;
    if (callbacks.on_validation) callbacks.on_validation(done, stats);
    return true;
  };
  const auto validation_due = [&](std::int64_t done) {
    return o.eval_every > 0 && done > 0 && done % o.eval_every == 0 &&
           at.eval_rows < done / o.eval_every;
  };

  if (runner.in_episode() && callbacks.notice) {
    callbacks.notice(fmt::format("resumed in the middle of training episode {}, after its step {}",
                                 at.episode + 1, runner.episode_steps()));
  }
  // Resumed after a stop that cut the last validation short: that validation first.
  if (!runner.in_episode() && validation_due(at.episode) && !validate(at.episode)) {
    checkpoint(at.episode);
    return {TrainingEnd::kStopped, at.episode};
  }
  std::int64_t steps_run = 0;  // low-level steps this process ran (for the sigterm-step hook)
  for (std::int64_t episode = at.episode; episode < o.episodes; ++episode) {
    const std::uint64_t seed = Runner::training_seed(o.seed, episode);
    if (!runner.in_episode()) runner.begin_episode(seed, ActMode::kExplore);
    while (!runner.advance()) {
      if (crash_requested(fmt::format("sigterm-step:{}", ++steps_run))) std::raise(SIGTERM);
      if (stopping()) {
        checkpoint(episode);  // with the episode's progress so far
        return {TrainingEnd::kStopped, episode};
      }
    }
    const EpisodeResult r = runner.finish_episode();
    at.total_steps += r.metrics.steps;
    const double wall_s = wall();
    progress.add(fmt::format("{},{},{},{:.3f},{},{}", episode + 1, seed, at.total_steps, wall_s,
                             r.decisions, metrics::csv_values(r.metrics)),
                 r.losses);
    const std::int64_t done = episode + 1;
    if (crash_requested(fmt::format("episode:{}", done))) crash_now();
    if (crash_requested(fmt::format("sigterm:{}", done))) std::raise(SIGTERM);
    if (callbacks.on_episode) callbacks.on_episode({done, o.episodes, at.total_steps, wall_s, &r});

    const bool validated = !validation_due(done) || validate(done);
    const bool stop = !validated || stopping();
    if (stop || (o.checkpoint_every > 0 && done % o.checkpoint_every == 0)) checkpoint(done);
    if (stop) return {TrainingEnd::kStopped, done};
  }
  runner.save_model(run_dir / "model");
  return {TrainingEnd::kFinished, o.episodes};
}

}  // namespace mthrl::runner
