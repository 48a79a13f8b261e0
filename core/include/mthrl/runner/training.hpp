#pragma once
// train(): a whole training run of a Runner into a run directory, as `mthrl train` runs it:
//
//   RUN_DIR/progress.csv   one row per training episode: episode, seed, total_steps, wall_s,
//                          decisions, every metric (TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,
//                          TTC_C,TTC_T,TR_train,steps,time_s: steps are the episode's own),
//                          then the means of the learners' update values ("low.critic_loss", ...)
//   RUN_DIR/eval.csv       one row per validation: episode (training episodes done), episodes,
//                          wall_s, and the mean of every metric over the validation episodes
//   RUN_DIR/model/         the policies' learned state (Runner::save_model), written every
//                          runner.checkpoint_every episodes and at the end
//   RUN_DIR/model-best/    the policies' state after the validation with the highest mean TR so
//                          far (the earliest of equal ones), and validation.yaml with its
//                          episode and TR: the model a test of the best-validated policy loads
//                          (`mthrl eval --model best`). Replaced whole: a crash leaves the old
//                          or the new one, and a resume writes it again
//   RUN_DIR/checkpoints/   ckpt-<episode>.state (runner/checkpoint.hpp): everything a resume
//                          needs, every runner.checkpoint_every episodes and on a stop request;
//                          the two newest are kept
//
// wall_s is the only column that differs between two runs with the same seed; everything else
// is bit-identical, also for a run that was killed and resumed (TrainingOptions::resume), any
// number of times. Validation runs greedy on Runner::validation_seed() episodes, disjoint from
// the training and test seeds.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "mthrl/export.hpp"
#include "mthrl/metrics/statistics.hpp"
#include "mthrl/runner/runner.hpp"

namespace mthrl::runner {

// What a progress display needs after each training episode.
struct TrainingProgress {
  std::int64_t episode = 0;   // 1-based: episodes done
  std::int64_t episodes = 0;  // the budget
  std::int64_t total_steps = 0;
  double wall_s = 0;
  const EpisodeResult* last = nullptr;
};

struct TrainingCallbacks {
  std::function<void(const TrainingProgress&)> on_episode;
  // After each validation, with the episodes done and the validation's statistics.
  std::function<void(std::int64_t episode, const metrics::SummaryStats&)> on_validation;
  // Asked after each low-level training step, between two validation episodes and after each
  // training episode: true writes a checkpoint and stops (in the middle of an episode, the
  // checkpoint holds the episode's progress, and a resume goes on with its next step; a
  // validation cut short runs again on resume).
  std::function<bool()> stop_requested;
  // One line for the user: a checkpoint that did not load and the one tried instead.
  std::function<void(const std::string&)> notice;
};

struct TrainingOptions {
  // Continue from the newest usable checkpoint in RUN_DIR/checkpoints (from the start when there
  // is none), cutting progress.csv and eval.csv back to the rows it covers.
  bool resume = false;
  // Recorded in every checkpoint; a resume refuses a checkpoint written with another hash (the
  // caller's fingerprint of the config, e.g. of RUN_DIR/config.yaml).
  std::uint64_t config_hash = 0;
};

enum class TrainingEnd { kFinished, kStopped };
struct TrainingOutcome {
  TrainingEnd end = TrainingEnd::kFinished;
  std::int64_t episodes_done = 0;  // whole training episodes, across resumes
};

// Trains up to runner.options().episodes episodes, writing into `run_dir` (created if needed).
// kStopped: stop_requested said so, and the checkpoint is written (runner.in_episode() tells
// whether it is one in the middle of an episode).
// Throws DivergenceError when a learner diverges (no checkpoint of the diverged state is
// written), std::runtime_error naming the file when a resume finds no usable checkpoint or logs
// that do not fit it.
MTHRL_API TrainingOutcome train(Runner& runner, const std::filesystem::path& run_dir,
                                const TrainingCallbacks& callbacks = {},
                                const TrainingOptions& options = {});

// Greedy episodes on `seeds`, in order: the metrics of each.
MTHRL_API std::vector<EpisodeResult> evaluate(Runner& runner, std::span<const std::uint64_t> seeds);

}  // namespace mthrl::runner
