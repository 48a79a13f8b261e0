#pragma once
// Runner: the multi-timescale loop of the paper's Algorithm 1, generic over the plugins and over
// the shape of a method (Table I): no high level (PPO, IDM + Stanley), a discrete, continuous or
// hybrid high level over a guidance, a learned or rule-based low level, a decision every step
// (n_max = 1) or every n_max steps at most. Methods differ only in their config.
//
// One episode, as Algorithm 1 numbers its lines:
//   3-5   s^h from the env; the high level acts on it: an option and normalised parameters for
//         every option (with mu^h and Q of every option for the safety correction)
//   6     the parameters mapped onto the guidance's bounds at s (Eq. 17), the guidance G_t built
//   7     the high-level safety correction (Eq. 8-9): when active, G^[s] is built from its
//         action, and that is what D^h stores
//   8-16  each low-level step: z = (s, G_u) -> a^l -> the low-level correction (Eq. 10) -> env
//         step -> G_u updated (Eq. 5) -> the safety assessment (C of Eq. 12 and the K terms of
//         R_s, Eq. 20) -> beta (Eq. 11: violation, i = n_max, C, or the episode's end) -> the
//         D^l row, whose target at beta uses the guidance of pi^h_* at s' (Eq. 7, 15) -> the low
//         level's update on its own cadence
// Without a safety module the three safety calls are skipped: each is then the identity.
//   17-20 on beta: r_h = mean of the segment's low-level rewards, or R_vio on a violation
//         (Eq. 2) -> the D^h row (s, executed (o, a^h), r_h, s') -> the high level's update
//
// Seeds: every stream derives from RunnerOptions::seed. Training, validation and test episodes
// draw env seeds from disjoint sets (training_seed(), validation_seed(), test_seed()), so no
// evaluation ever runs on a training episode and no tuning on validation touches the test block.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mthrl/bootstrap_target.hpp"
#include "mthrl/env.hpp"
#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/metrics/episode_metrics.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/runner/high_action_map.hpp"
#include "mthrl/runner/runner_options.hpp"
#include "mthrl/runner/scene_snapshot.hpp"
#include "mthrl/safety.hpp"
#include "mthrl/target_policy.hpp"

namespace mthrl {
class Registry;
struct ExperimentConfig;
}  // namespace mthrl

namespace mthrl::runner {

// The plugin objects of one experiment.
struct Hierarchy {
  std::shared_ptr<Env> env{};            // required
  std::shared_ptr<Guidance> guidance{};  // required with a high level
  std::shared_ptr<Policy> high{};        // null: a flat method
  std::shared_ptr<Policy> low{};         // required
  std::shared_ptr<Safety> safety{};      // null: no safety mechanism (every call the identity)
};

// Makes the objects that `config` names. Throws ConfigError (at the offending section) for a
// combination the runner cannot run: no env or low level, a high level without guidance.
MTHRL_API Hierarchy make_hierarchy(const ExperimentConfig& config, const Registry& registry);

// What one episode did.
struct EpisodeResult {
  std::uint64_t seed = 0;
  metrics::EpisodeSummary metrics;
  std::int64_t decisions = 0;  // high-level decisions (0 without a high level)
  // Mean of each value the learners' update() reported during the episode, named
  // "high.critic_loss", "low.actor_loss", ...; counts as "high.updates" / "low.updates".
  std::vector<std::pair<std::string, double>> losses;
};

// Where the time of run_episode() goes, when profiling is on (Runner::set_profiling): seconds of
// wall time in each part, summed over the episodes since it was turned on.
struct RunnerProfile {
  double env = 0;          // Env::reset, step, observe
  double guidance = 0;     // action space, build, encode and update (Eq. 5)
  double high_act = 0;     // the high level's act()
  double low_act = 0;      // the low level's act()
  double low_update = 0;   // the low level's observe() and update(), the Eq. 15 target included
  double high_update = 0;  // the high level's observe() and update()
  double safety = 0;       // the safety module's corrections and assessments (its builds too)
  double bootstrap = 0;    // of low_update: the Eq. 15 rewrite (target decisions, rebuilt guidance)
  double total = 0;        // the whole of run_episode()
  std::int64_t steps = 0;  // low-level steps
};

// A learner diverged: what() names the value ("low.critic_loss = nan") and where it happened.
class MTHRL_API DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MTHRL_API Runner {
 public:
  // Sets the policies up (spaces from the env and the guidance, seeds from options.seed) and,
  // where the low level's target can be replaced, installs the Eq. 15 bootstrap. Throws
  // std::invalid_argument for an unusable combination (e.g. low_bootstrap high_target_guidance
  // with a high level that has no target networks).
  Runner(Hierarchy hierarchy, const RunnerOptions& options);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // One episode from env seed `seed`. kExplore trains (D^l and D^h rows observed, learners
  // updated) and counts as a training episode for the safety module's schedule; kGreedy
  // evaluates and learns nothing. A learner whose update reports a non-finite value (a loss
  // that diverged) stops the episode with DivergenceError.
  EpisodeResult run_episode(std::uint64_t seed, ActMode mode);

  // The same episode in steps, for a training loop that can stop between two of them:
  // begin_episode(), advance() until it returns true, then finish_episode() (run_episode() is
  // exactly these). advance() runs one low-level step, and the high-level decision before it when
  // one is due; it returns true when the episode is over. std::logic_error when called out of
  // that order.
  void begin_episode(std::uint64_t seed, ActMode mode);
  bool advance();
  EpisodeResult finish_episode();
  // Between begin_episode() and finish_episode(); and the low-level steps of that episode so far.
  bool in_episode() const { return in_episode_; }
  std::int64_t episode_steps() const { return metrics_.steps(); }

  // Times the parts of every later episode (a few clock reads per step) into profile().
  void set_profiling(bool on);
  const RunnerProfile& profile() const { return profile_; }

  // Where each step's metrics sample goes (eval's steps.csv); empty: nowhere.
  void set_step_sink(metrics::EpisodeMetrics::StepSink sink);
  // The guidance being driven (G_u, up to date with the env's scene after the last step), as a
  // step sink sees it; null for a method without a high level.
  const MotionGuidance* current_guidance() const { return hierarchy_.high ? &guidance_ : nullptr; }

  // The learned state of the policies (high.state, low.state in `dir`; only learners write),
  // atomically. load_model() throws std::runtime_error naming the file when one is missing or
  // does not fit these policies.
  void save_model(const std::filesystem::path& dir) const;
  void load_model(const std::filesystem::path& dir);

  // The runner's own state between two episodes, for a checkpoint (runner/checkpoint.hpp): the
  // training episodes run (the safety schedule's clock), the D^l rows observed, and the Eq. 15
  // side data of the rows still in the low level's replay. load_state() is all or nothing and
  // throws nn::ArchiveError naming "runner state" and the problem.
  void save_state(std::ostream& out) const;
  void load_state(std::istream& in);
  // A training episode in progress (in_episode()), for a checkpoint between two of its steps:
  // everything advance() and finish_episode() read that is not in the env's, the policies' or
  // the safety module's state (runner/episode_progress.hpp). load_episode_state() resumes it
  // (after load_state(), which ends any episode in progress); all or nothing, nn::ArchiveError
  // naming "episode state".
  void save_episode_state(std::ostream& out) const;
  void load_episode_state(std::istream& in);

  const RunnerOptions& options() const { return options_; }
  const Hierarchy& hierarchy() const { return hierarchy_; }
  bool learns() const;

  // Env seeds of the k-th training, validation and test episode. The three sets are disjoint by
  // construction (the top two bits tell them apart); test seeds are the plain block
  // base + k (below 2^62) that `mthrl eval --seed-base` moves.
  static std::uint64_t training_seed(std::uint64_t run_seed, std::int64_t k);
  static std::uint64_t validation_seed(std::uint64_t run_seed, std::int64_t k);
  static std::uint64_t test_seed(std::uint64_t base, std::int64_t k);

 private:
  class SegmentEnds;  // the Eq. 15 side data of the D^l rows (runner.cpp)

  void decide(ActMode mode);
  // One low-level step; true when it ends the segment (beta).
  bool low_step(ActMode mode);
  void finish_segment(ActMode mode);
  void add_stats(const char* level, const UpdateStats& stats);
  void rewrite_next_observation(const BootstrapBatch& batch, nn::Matrix& next_observation);
  void rewrite_next_value(const BootstrapBatch& batch, const nn::Matrix& next_observation,
                          nn::Matrix& next_value);
  // Rows of `batch` whose transition ended a segment without a terminal state, their s'^h, and
  // the high-level target policy's decisions there; false when there is none.
  bool decide_at_segment_ends(const BootstrapBatch& batch, const nn::Matrix& next_observation);

  Hierarchy hierarchy_;
  RunnerOptions options_;
  std::size_t observation_size_ = 0, encoding_size_ = 0;
  std::size_t steering_index_ = 0, acceleration_index_ = 1;  // in the env's action
  std::int64_t low_observed_ = 0;  // D^l rows given to the low level (its observe() count)
  bool low_learns_ = false, high_learns_ = false;
  HighActionMap high_map_;
  TargetPolicy* high_target_ = nullptr;
  ActionValueQuery* low_value_ = nullptr;
  std::int64_t training_episodes_ = 0;  // kExplore episodes run (the safety schedule's clock)
  bool high_correction_active_ = false;
  HighCorrection correction_;
  std::unique_ptr<SegmentEnds> segment_ends_;
  metrics::EpisodeMetrics metrics_;
  bool profiling_ = false;
  RunnerProfile profile_;

  // The episode in progress.
  bool in_episode_ = false;
  ActMode episode_mode_ = ActMode::kGreedy;
  EpisodeResult episode_;      // its seed and decisions so far
  bool segment_open_ = false;  // decided, and the segment has not ended yet
  StepResult step_{};
  std::vector<float> z_, next_z_, high_state_;  // z = (s, G_u); s^h at the decision
  HighActionSpace space_;
  HighAction action_;
  MotionGuidance guidance_;
  PolicyOutput high_out_, high_executed_, low_out_;
  Transition low_transition_, high_transition_;
  int segment_steps_ = 0;
  double segment_reward_ = 0;
  std::vector<std::pair<std::string, double>> stat_sums_;
  std::vector<std::int64_t> stat_counts_;

  // Scratch of the bootstrap hook.
  std::vector<Eigen::Index> end_rows_;
  nn::Matrix end_states_;
  TargetDecisions decisions_;
  std::vector<double> decision_values_;
  HighActionSpace hook_space_;
  HighAction hook_action_;
  MotionGuidance hook_guidance_;
};

}  // namespace mthrl::runner
