// `mthrl train CONFIG [--set KEY=VALUE]... [--run-dir DIR]`: trains the method of CONFIG with the
// runner of Algorithm 1 and writes its run directory (runner/training.hpp): config.yaml (the
// resolved config), run.yaml, progress.csv, eval.csv and model/. Bad input is reported before
// anything is written.

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "clock_text.hpp"
#include "mthrl/config/resolved.hpp"
#include "mthrl/runner/training.hpp"
#include "run_setup.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

struct TrainArgs {
  std::string file;
  std::vector<std::string> overrides;
  std::string run_dir;
};

// A live line on a terminal (redrawn at most 5 times a second), else a plain line every 5% of
// the episodes.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(std::int64_t episodes)
      : terminal_(::isatty(STDERR_FILENO) == 1), every_(std::max<std::int64_t>(1, episodes / 20)) {}

  void episode(const runner::TrainingProgress& p) {
    const bool last = p.episode == p.episodes;
    if (terminal_ ? p.wall_s - shown_ < 0.2 && !last : p.episode % every_ != 0 && !last) return;
    shown_ = p.wall_s;
    const double rate = p.wall_s > 0 ? static_cast<double>(p.total_steps) / p.wall_s : 0;
    const double eta =
        p.wall_s / static_cast<double>(p.episode) * static_cast<double>(p.episodes - p.episode);
    const std::string line =
        fmt::format("episode {}/{}  {:.0f} steps/s  ETA {}  TR {:.2f}", p.episode, p.episodes, rate,
                    clock_text(eta), p.last->metrics.tr);
    if (terminal_) {
      std::fprintf(stderr, "\r%-78s%s", line.c_str(), last ? "\n" : "");
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }

  void validation(std::int64_t episode, const metrics::SummaryStats& stats) const {
    std::fprintf(stderr, "%svalidation after %lld episodes: TR %.2f  DS %.2f  CR %.0f%%\n",
                 terminal_ ? "\r" : "", static_cast<long long>(episode),
                 stats[metrics::Metric::kTR].mean, stats[metrics::Metric::kDS].mean,
                 100 * stats[metrics::Metric::kCREpisode].mean);
  }

 private:
  bool terminal_;
  std::int64_t every_;
  double shown_ = -1;
};

int train_verb(const Registry& registry, const TrainArgs& args) {
  PreparedRun run = prepare_run(registry, args.file, args.overrides);
  const std::filesystem::path run_dir =
      args.run_dir.empty() ? default_run_dir(args.file) : std::filesystem::path(args.run_dir);
  if (std::filesystem::exists(run_dir) && !std::filesystem::is_empty(run_dir)) {
    throw std::invalid_argument(fmt::format(
        "{}: already exists and is not empty; choose another --run-dir", run_dir.string()));
  }
  std::filesystem::create_directories(run_dir);
  write_resolved_config(run_dir / "config.yaml", run.config, registry);
  write_run_info(run_dir, std::filesystem::path(args.file).stem().string(), args.file);

  const runner::RunnerOptions& o = run.runner->options();
  fmt::print(stderr, "training {} for {} episodes (seed {}) into {}\n", args.file, o.episodes,
             o.seed, run_dir.string());
  ProgressDisplay display(o.episodes);
  runner::train(
      *run.runner, run_dir,
      {.on_episode = [&](const runner::TrainingProgress& p) { display.episode(p); },
       .on_validation = [&](std::int64_t episode,
                            const metrics::SummaryStats& s) { display.validation(episode, s); }});
  fmt::print("{}\n", run_dir.string());
  return kExitOk;
}

}  // namespace

Handler add_train_verb(CLI::App& app, HostContext& context) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* verb = app.add_subcommand("train", "Train a method (Algorithm 1) into a run directory");
  verb->add_option("CONFIG", args->file, "The experiment config (YAML)")->required();
  verb->add_option("--set", args->overrides, "Override a key, e.g. --set runner.episodes=10")
      ->type_name("KEY=VALUE");
  verb->add_option("--run-dir", args->run_dir,
                   "Where to write the run (default runs/<config>-<yyyymmdd-hhmmss>); must not "
                   "exist or be empty")
      ->type_name("DIR");
  return [&context, args] { return train_verb(context.registry, *args); };
}

}  // namespace mthrl::host
