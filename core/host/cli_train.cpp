// `mthrl train CONFIG [--set KEY=VALUE]... [--run-dir DIR]`: trains the method of CONFIG with the
// runner of Algorithm 1 and writes its run directory (runner/training.hpp): config.yaml (the
// resolved config), run.yaml, progress.csv, eval.csv, model/ and checkpoints/. Bad input is
// reported before anything is written.
// `mthrl train --resume RUN_DIR`: continues a killed or stopped run from its newest usable
// checkpoint, with the run's own config.yaml; the result is bit-identical to an uninterrupted run.
// SIGINT or SIGTERM: the current episode ends, a checkpoint is written, exit status 130 or 143.

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <optional>

#include "clock_text.hpp"
#include "mthrl/config/resolved.hpp"
#include "mthrl/hash/fnv1a.hpp"
#include "mthrl/runner/training.hpp"
#include "run_lock.hpp"
#include "run_setup.hpp"
#include "stop_request.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

struct TrainArgs {
  std::string file;
  std::vector<std::string> overrides;
  std::string run_dir;
  std::string resume;
};

// The fingerprint of the run's resolved config that its checkpoints record.
std::uint64_t config_hash(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "config.yaml", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return hash::fnv1a(text);
}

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

// A fresh run directory for CONFIG: the run is prepared (everything checked) before any file.
std::filesystem::path start_run(const Registry& registry, const TrainArgs& args, PreparedRun& run,
                                std::optional<RunLock>& lock) {
  if (args.file.empty()) throw std::invalid_argument("train: give a CONFIG, or --resume RUN_DIR");
  run = prepare_run(registry, args.file, args.overrides);
  const std::filesystem::path run_dir =
      args.run_dir.empty() ? default_run_dir(args.file) : std::filesystem::path(args.run_dir);
  if (std::filesystem::exists(run_dir) && !std::filesystem::is_empty(run_dir)) {
    throw std::invalid_argument(
        fmt::format("{}: already exists and is not empty; choose another --run-dir, or --resume it",
                    run_dir.string()));
  }
  std::filesystem::create_directories(run_dir);
  lock.emplace(run_dir);
  write_resolved_config(run_dir / "config.yaml", run.config, registry);
  write_run_info(run_dir, std::filesystem::path(args.file).stem().string(), args.file);
  return run_dir;
}

// The run directory of --resume, its runner prepared from its own config.yaml.
std::filesystem::path reopen_run(const Registry& registry, const TrainArgs& args, PreparedRun& run,
                                 std::optional<RunLock>& lock) {
  if (!args.file.empty() || !args.overrides.empty() || !args.run_dir.empty()) {
    throw std::invalid_argument(
        "train --resume RUN_DIR: takes no CONFIG, --set or --run-dir (the run keeps its config)");
  }
  const std::filesystem::path run_dir(args.resume);
  for (const char* part : {"run.yaml", "config.yaml"}) {
    if (!std::filesystem::is_regular_file(run_dir / part)) {
      throw std::invalid_argument(
          fmt::format("{}: not a run directory of `mthrl train` (no {}); nothing to resume",
                      run_dir.string(), part));
    }
  }
  lock.emplace(run_dir);
  run = prepare_run(registry, run_dir / "config.yaml", {});
  return run_dir;
}

int train_verb(const Registry& registry, const TrainArgs& args) {
  PreparedRun run;
  std::optional<RunLock> lock;  // held until the training ends
  const bool resume = !args.resume.empty();
  const std::filesystem::path run_dir =
      resume ? reopen_run(registry, args, run, lock) : start_run(registry, args, run, lock);

  const runner::RunnerOptions& o = run.runner->options();
  fmt::print(stderr, "{} {} for {} episodes (seed {}) into {}\n", resume ? "resuming" : "training",
             resume ? run_dir.string() : args.file, o.episodes, o.seed, run_dir.string());
  ProgressDisplay display(o.episodes);
  install_stop_handlers();
  const runner::TrainingOutcome outcome = runner::train(
      *run.runner, run_dir,
      {.on_episode = [&](const runner::TrainingProgress& p) { display.episode(p); },
       .on_validation = [&](std::int64_t episode,
                            const metrics::SummaryStats& s) { display.validation(episode, s); },
       .stop_requested = [] { return stop_signal() != 0; },
       .notice = [](const std::string& line) { fmt::print(stderr, "{}\n", line); }},
      {.resume = resume, .config_hash = config_hash(run_dir)});
  if (outcome.end == runner::TrainingEnd::kStopped) {
    const std::string where =
        run.runner->in_episode()
            ? fmt::format("in training episode {} (its steps so far are in the checkpoint)",
                          outcome.episodes_done + 1)
            : fmt::format("after episode {}", outcome.episodes_done);
    fmt::print(stderr,
               "\nstopped by {} {}; checkpoint written; continue with: mthrl train --resume {}\n",
               signal_name(stop_signal()), where, run_dir.string());
    return 128 + stop_signal();
  }
  fmt::print("{}\n", run_dir.string());
  return kExitOk;
}

}  // namespace

Handler add_train_verb(CLI::App& app, HostContext& context) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* verb = app.add_subcommand("train", "Train a method (Algorithm 1) into a run directory");
  verb->add_option("CONFIG", args->file, "The experiment config (YAML)");
  verb->add_option("--set", args->overrides, "Override a key, e.g. --set runner.episodes=10")
      ->type_name("KEY=VALUE");
  verb->add_option("--run-dir", args->run_dir,
                   "Where to write the run (default runs/<config>-<yyyymmdd-hhmmss>); must not "
                   "exist or be empty")
      ->type_name("DIR");
  verb->add_option("--resume", args->resume,
                   "Continue the run in RUN_DIR from its newest usable checkpoint (bit-identical "
                   "to an uninterrupted run); no CONFIG then")
      ->type_name("RUN_DIR");
  return [&context, args] { return train_verb(context.registry, *args); };
}

}  // namespace mthrl::host
