#include "mthrl/runner/training.hpp"

#include <fmt/format.h>

#include <chrono>
#include <sstream>

#include "mthrl/metrics/episode_log.hpp"
#include "progress_log.hpp"

namespace mthrl::runner {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

std::vector<std::string> with_metrics(std::vector<std::string> first) {
  const std::vector<std::string> metric = split_csv(metrics::csv_columns());
  first.insert(first.end(), metric.begin(), metric.end());
  return first;
}

// The means of a validation, in the order of metrics::csv_columns().
std::vector<std::string> mean_cells(const metrics::SummaryStats& stats) {
  std::vector<std::string> cells;
  for (metrics::Metric m : metrics::kEpisodeColumns)
    cells.push_back(fmt::format("{}", stats[m].mean));
  return cells;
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
  ProgressLog progress(
      run_dir / "progress.csv",
      with_metrics({"episode", "seed", "steps", "total_steps", "wall_s", "decisions"}));
  ProgressLog validation(run_dir / "eval.csv", with_metrics({"episode", "episodes", "wall_s"}));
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
    std::vector<std::string> cells = {
        fmt::format("{}", episode + 1),     fmt::format("{}", seed),
        fmt::format("{}", r.metrics.steps), fmt::format("{}", total_steps),
        fmt::format("{:.3f}", wall_s),      fmt::format("{}", r.decisions)};
    const std::vector<std::string> metric = split_csv(metrics::csv_values(r.metrics));
    cells.insert(cells.end(), metric.begin(), metric.end());
    progress.add(cells, r.losses);
    if (callbacks.on_episode)
      callbacks.on_episode({episode + 1, o.episodes, total_steps, wall_s, &r});

    const std::int64_t done = episode + 1;
    if (o.eval_every > 0 && done % o.eval_every == 0) {
      std::vector<metrics::EpisodeSummary> summaries;
      for (const EpisodeResult& v : evaluate(runner, validation_seeds)) {
        summaries.push_back(v.metrics);
      }
      const metrics::SummaryStats stats = metrics::summarize(summaries);
      std::vector<std::string> row = {fmt::format("{}", done), fmt::format("{}", summaries.size()),
                                      fmt::format("{:.3f}", wall())};
      const std::vector<std::string> means = mean_cells(stats);
      row.insert(row.end(), means.begin(), means.end());
      validation.add(row, {});
      if (callbacks.on_validation) callbacks.on_validation(done, stats);
    }
    if (o.checkpoint_every > 0 && done % o.checkpoint_every == 0)
      runner.save_model(run_dir / "model");
  }
  runner.save_model(run_dir / "model");
}

}  // namespace mthrl::runner
