#include "mthrl/runner/runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "episode_progress.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/state_io.hpp"
#include "mthrl/runner/segment.hpp"
#include "mthrl/scene_consumer.hpp"

namespace mthrl::runner {

// For each D^l row (by the low learner's observe() sequence number, modulo its replay
// capacity): whether its transition ended a high-level segment without a terminal state, and
// then the scene it ended in, from which the Eq. 15 target rebuilds the guidance.
class Runner::SegmentEnds {
 public:
  explicit SegmentEnds(std::int64_t capacity)
      : entries_(static_cast<std::size_t>(std::max<std::int64_t>(capacity, 1))) {}

  void record(std::int64_t transition, bool ends, const DrivingScene& scene) {
    Entry& e = entries_[slot(transition)];
    e.ends = ends;
    if (ends) e.scene.capture(scene);
  }
  bool ends(std::int64_t transition) const { return entries_[slot(transition)].ends; }
  std::int64_t capacity() const { return static_cast<std::int64_t>(entries_.size()); }

  // One row per entry that ends a segment, of the first `observed` rows: its slot, then its
  // scene (SceneSnapshot::store).
  nn::MatrixR<double> table(std::int64_t observed) const {
    const std::size_t used = static_cast<std::size_t>(std::min(observed, capacity()));
    std::vector<std::size_t> slots;
    for (std::size_t i = 0; i < used; ++i) {
      if (entries_[i].ends) slots.push_back(i);
    }
    nn::MatrixR<double> out(static_cast<Eigen::Index>(slots.size()), kColumns);
    for (std::size_t j = 0; j < slots.size(); ++j) {
      const auto row = static_cast<Eigen::Index>(j);
      out(row, 0) = static_cast<double>(slots[j]);
      entries_[slots[j]].scene.store(std::span<double, SceneSnapshot::kValues>(
          out.row(row).data() + 1, SceneSnapshot::kValues));
    }
    return out;
  }
  // The entries of table(); throws std::invalid_argument for a row that is not one.
  void restore(const nn::MatrixR<double>& table) {
    std::vector<Entry> entries(entries_.size());
    for (Eigen::Index row = 0; row < table.rows(); ++row) {
      const double slot = table(row, 0);
      if (!(slot >= 0 && slot < static_cast<double>(entries.size())) || std::floor(slot) != slot) {
        throw std::invalid_argument(fmt::format("segment end {}: no slot {}", row, slot));
      }
      Entry& e = entries[static_cast<std::size_t>(slot)];
      e.ends = true;
      e.scene.restore(std::span<const double, SceneSnapshot::kValues>(table.row(row).data() + 1,
                                                                      SceneSnapshot::kValues));
    }
    entries_ = std::move(entries);
  }
  static constexpr Eigen::Index kColumns = 1 + SceneSnapshot::kValues;
  const SceneSnapshot& scene(std::int64_t transition) const {
    return entries_[slot(transition)].scene;
  }

 private:
  struct Entry {
    bool ends = false;
    SceneSnapshot scene;
  };
  std::size_t slot(std::int64_t transition) const {
    return static_cast<std::size_t>(transition) % entries_.size();
  }
  std::vector<Entry> entries_;
};

namespace {

// The fields of Runner::save_state, staged here so that a load assigns them only once they all
// fit.
struct RunnerState {
  std::int64_t training_episodes = 0, low_observed = 0, capacity = 0;
  nn::MatrixR<double> segment_ends;

  void visit_state(rl::StateVisitor& v) {
    v.integer("training_episodes", training_episodes);
    v.integer("low_observed", low_observed);
    v.constant("segment_ends/capacity", capacity);
    v.table("segment_ends/table", segment_ends);
  }
};

// Adds the wall time of its scope to `slot` when `on`.
class Timed {
 public:
  Timed(bool on, double& slot) : slot_(on ? &slot : nullptr) {
    if (slot_ != nullptr) start_ = std::chrono::steady_clock::now();
  }
  ~Timed() {
    if (slot_ != nullptr) {
      *slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
  }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

 private:
  double* slot_;
  std::chrono::steady_clock::time_point start_;
};

constexpr std::uint64_t kSeedBits = (std::uint64_t{1} << 62) - 1;

// Index of `name` in the env's action names, or `fallback` when it has none by that name.
std::size_t action_index(const EnvSpec& spec, const char* name, std::size_t fallback) {
  const auto it = std::find(spec.action_names.begin(), spec.action_names.end(), name);
  return it == spec.action_names.end() ? fallback
                                       : static_cast<std::size_t>(it - spec.action_names.begin());
}

}  // namespace

std::uint64_t Runner::training_seed(std::uint64_t run_seed, std::int64_t k) {
  return (std::uint64_t{2} << 62) |
         (rl::derive_seed(run_seed, fmt::format("train/{}", k)) & kSeedBits);
}

std::uint64_t Runner::validation_seed(std::uint64_t run_seed, std::int64_t k) {
  return (std::uint64_t{3} << 62) |
         (rl::derive_seed(run_seed, fmt::format("validation/{}", k)) & kSeedBits);
}

std::uint64_t Runner::test_seed(std::uint64_t base, std::int64_t k) {
  const std::uint64_t seed = base + static_cast<std::uint64_t>(k);
  if (seed > kSeedBits || seed < base) {
    throw std::invalid_argument(
        fmt::format("test seeds must stay below 2^62, got {} + {}", base, k));
  }
  return seed;
}

Runner::Runner(Hierarchy hierarchy, const RunnerOptions& options)
    : hierarchy_(std::move(hierarchy)), options_(options) {
  Hierarchy& h = hierarchy_;
  if (!h.env || !h.low) throw std::invalid_argument("runner: needs an env and a low level");
  if (h.high && !h.guidance) throw std::invalid_argument("runner: a high level needs a guidance");
  const EnvSpec& spec = h.env->spec();
  observation_size_ = spec.observation_size;
  encoding_size_ = h.guidance ? h.guidance->encoding_size() : 0;
  z_.assign(observation_size_ + encoding_size_, 0.0f);
  next_z_ = z_;
  high_state_.assign(observation_size_, 0.0f);
  steering_index_ = action_index(spec, "steering", 0);
  acceleration_index_ = action_index(spec, "acceleration", 1);

  if (h.high) {
    // The options and their parameter counts do not depend on the state: read them once.
    h.env->reset(rl::derive_seed(options_.seed, "probe"));
    high_map_ = HighActionMap(h.guidance->action_space(h.env->scene()));
    h.high->setup(
        high_map_.policy_setup(observation_size_, rl::derive_seed(options_.seed, "high")));
    high_learns_ = h.high->learns();
    high_target_ = dynamic_cast<TargetPolicy*>(h.high.get());
  }
  PolicySetup low_setup{.observation_size = observation_size_ + encoding_size_,
                        .continuous = spec.action,
                        .seed = rl::derive_seed(options_.seed, "low")};
  h.low->setup(low_setup);
  low_learns_ = h.low->learns();
  low_value_ = dynamic_cast<ActionValueQuery*>(h.low.get());
  if (h.safety) {
    h.safety->setup({.control_period = spec.control_period,
                     .training_episodes = options_.episodes,
                     .seed = rl::derive_seed(options_.seed, "safety"),
                     .action = spec.action,
                     .steering_index = steering_index_,
                     .acceleration_index = acceleration_index_});
  }
  if (auto* consumer = dynamic_cast<SceneConsumer*>(h.low.get())) {
    consumer->bind_scene(&h.env->scene(), h.guidance ? &guidance_ : nullptr);
  }

  // Eq. 7 / 15: the low-level target where the high level terminated.
  auto* target = dynamic_cast<BootstrapTarget*>(h.low.get());
  if (target == nullptr || !h.high || !low_learns_ ||
      options_.low_bootstrap == LowBootstrap::kStored) {
    return;
  }
  if (high_target_ == nullptr) {
    throw std::invalid_argument(
        "runner.low_bootstrap: the low level's target at a termination needs a high level "
        "with target networks (dqn, pac, td3, sac); set runner.low_bootstrap: stored");
  }
  segment_ends_ = std::make_unique<SegmentEnds>(target->replay_capacity());
  BootstrapHook hook;
  if (options_.low_bootstrap == LowBootstrap::kHighTargetGuidance) {
    hook.rewrite_next_observation = [this](const BootstrapBatch& b, nn::Matrix& z) {
      rewrite_next_observation(b, z);
    };
  } else {
    hook.rewrite_next_value = [this](const BootstrapBatch& b, const nn::Matrix& z, nn::Matrix& v) {
      rewrite_next_value(b, z, v);
    };
  }
  target->set_bootstrap_hook(std::move(hook));
}

Runner::~Runner() = default;

bool Runner::learns() const { return low_learns_ || high_learns_; }

void Runner::set_profiling(bool on) {
  profiling_ = on;
  profile_ = {};
}

void Runner::set_step_sink(metrics::EpisodeMetrics::StepSink sink) {
  metrics_.set_step_sink(std::move(sink));
}

EpisodeResult Runner::run_episode(std::uint64_t seed, ActMode mode) {
  Timed whole(profiling_, profile_.total);
  begin_episode(seed, mode);
  while (!advance()) {
  }
  return finish_episode();
}

void Runner::begin_episode(std::uint64_t seed, ActMode mode) {
  episode_ = {};
  episode_.seed = seed;
  episode_mode_ = mode;
  stat_sums_.clear();
  stat_counts_.clear();
  Env& env = *hierarchy_.env;
  if (hierarchy_.safety) hierarchy_.safety->begin_episode(training_episodes_, mode);
  if (mode == ActMode::kExplore) ++training_episodes_;
  {
    Timed t(profiling_, profile_.env);
    env.reset(seed);
    env.observe_normalised(std::span<float>(z_).first(observation_size_));
  }
  metrics_.begin(env.scene());
  step_ = {};
  segment_open_ = false;
  in_episode_ = true;
}

bool Runner::advance() {
  if (!in_episode_) throw std::logic_error("runner: advance() outside an episode");
  const ActMode mode = episode_mode_;
  if (!segment_open_) {
    // Lines 3-7: a high-level decision at s^h_t.
    if (hierarchy_.high) {
      decide(mode);
      ++episode_.decisions;
    }
    segment_steps_ = 0;
    segment_reward_ = 0;
    segment_open_ = true;
  }
  // Lines 8-16: one low-level step of the segment; beta ends it.
  if (!low_step(mode)) return false;
  // Lines 17-20: the high-level transition of the segment.
  if (hierarchy_.high) finish_segment(mode);
  segment_open_ = false;
  return step_.done();
}

EpisodeResult Runner::finish_episode() {
  if (!in_episode_) throw std::logic_error("runner: finish_episode() outside an episode");
  in_episode_ = false;
  EpisodeResult result = std::move(episode_);
  result.metrics = metrics_.finish();
  for (std::size_t i = 0; i < stat_sums_.size(); ++i) {
    result.losses.emplace_back(stat_sums_[i].first,
                               stat_sums_[i].second / static_cast<double>(stat_counts_[i]));
  }
  return result;
}

void Runner::decide(ActMode mode) {
  const DrivingScene& scene = hierarchy_.env->scene();
  const Guidance& guidance = *hierarchy_.guidance;
  std::copy_n(z_.begin(), observation_size_, high_state_.begin());
  {
    Timed t(profiling_, profile_.guidance);
    guidance.action_space_into(scene, space_);  // the bounds at s (Eq. 17)
  }
  {
    // Lines 4-5: a^h for every option, then (o_t, a^h_t) by Q^h.
    Timed t(profiling_, profile_.high_act);
    hierarchy_.high->act(high_state_, mode, high_out_);
  }
  {
    // Line 6: G_t = Psi(o_t, a^h_t), the normalised parameters mapped onto this state's bounds.
    Timed t(profiling_, profile_.guidance);
    high_map_.to_action(high_out_, space_, action_);
    guidance.build_into(action_, scene, guidance_);
  }
  // Line 7: the high-level safety correction (Eq. 8-9); when active, G^[s] replaces G_t. D^h
  // stores what the guidance executes, normalised again.
  high_correction_active_ = false;
  if (hierarchy_.safety) {
    Timed t(profiling_, profile_.safety);
    const HighCorrectionInput in{
        .scene = scene,
        .selected = high_out_,
        .space = space_,
        .guidance = guidance_,
        .to_action = [this](int option, std::span<const double> values,
                            HighAction& out) { high_map_.to_action(option, values, space_, out); },
        .build = [&](const HighAction& a,
                     MotionGuidance& out) { guidance.build_into(a, scene, out); }};
    hierarchy_.safety->correct_high(in, correction_);
    high_correction_active_ = correction_.active;
    if (correction_.active) guidance.build_into(correction_.action, scene, guidance_);
  }
  Timed t(profiling_, profile_.guidance);
  high_map_.to_executed(high_out_, guidance_.action, space_, high_executed_);
  guidance.encode(guidance_, std::span<float>(z_).subspan(observation_size_));
}

bool Runner::low_step(ActMode mode) {
  Env& env = *hierarchy_.env;
  {
    // Line 9: a^l from z = (s, G_u).
    Timed t(profiling_, profile_.low_act);
    hierarchy_.low->act(z_, mode, low_out_);
  }
  bool low_corrected = false;
  if (hierarchy_.safety) {
    // Line 10: the low-level safety correction (Eq. 10), in place.
    Timed t(profiling_, profile_.safety);
    low_corrected =
        hierarchy_.safety->correct_low({.scene = env.scene(),
                                        .z = z_,
                                        .guidance = hierarchy_.guidance ? &guidance_ : nullptr,
                                        .action_value = low_value_},
                                       low_out_.continuous);
  }
  {
    // Line 11.
    Timed t(profiling_, profile_.env);
    step_ = env.step(low_out_.continuous);
    env.observe_normalised(std::span<float>(next_z_).first(observation_size_));
  }
  ++segment_steps_;
  ++profile_.steps;
  const DrivingScene& scene = env.scene();
  if (hierarchy_.guidance) {
    // Line 12: G_u follows the ego (Eq. 5).
    Timed t(profiling_, profile_.guidance);
    hierarchy_.guidance->update_and_encode(guidance_, scene,
                                           std::span<float>(next_z_).subspan(observation_size_));
  }
  // Line 13: the safety assessment (C of Eq. 12, the K terms of R_s in Eq. 20), then beta
  // (Eq. 11). A flat method has one segment: the episode.
  SafetyAssessment assessment;
  if (hierarchy_.safety) {
    Timed t(profiling_, profile_.safety);
    assessment = hierarchy_.safety->assess(scene, hierarchy_.guidance ? &guidance_ : nullptr,
                                           high_correction_active_);
  }
  const bool violation = scene.violation().any();
  double reward = step_.reward + assessment.reward;  // R^l = R_s + R_e + R_c
  // The training-only terms of the shaping section; skipped at 0, so the paper's reward is
  // bit for bit what it was.
  if (options_.shaping.any()) {
    reward +=
        shaping_reward(options_.shaping, {.guidance = hierarchy_.guidance ? &guidance_ : nullptr,
                                          .violation = violation,
                                          .acceleration = low_out_.continuous[acceleration_index_],
                                          .training_episode = training_episodes_});
  }
  segment_reward_ += reward;
  const bool beta = segment_ends({.violation = violation,
                                  .episode_over = step_.done(),
                                  .safety_termination = assessment.terminate,
                                  .steps = segment_steps_,
                                  .n_max = hierarchy_.high ? options_.n_max : segment_steps_ + 1});
  metrics_.record_step(
      scene, {.steering = low_out_.continuous[steering_index_],
              .acceleration = low_out_.continuous[acceleration_index_],
              .scoring_reward = step_.reward,
              .training_reward = reward,
              .period = env.spec().control_period,
              .target_lane = hierarchy_.guidance ? guidance_.target_lane : scene.ego().lane,
              .safety = {.risk_high = assessment.risk_high,
                         .risk_low = assessment.risk_low,
                         .high_corrected = high_correction_active_,
                         .low_corrected = low_corrected,
                         .stop = assessment.terminate}});
  // Line 14: the D^l row and the low level's update.
  if (mode == ActMode::kExplore && low_learns_) {
    Timed timed(profiling_, profile_.low_update);
    if (segment_ends_) segment_ends_->record(low_observed_, beta && !step_.terminated, scene);
    Transition& t = low_transition_;  // assigned field by field: no allocation per step
    t.observation = z_;
    t.action = low_out_;
    t.reward = reward;
    t.next_observation = next_z_;
    t.terminated = step_.terminated;
    t.truncated = step_.truncated;
    hierarchy_.low->observe(t);
    ++low_observed_;
    add_stats("low", hierarchy_.low->update());
  }
  // Line 15: z <- z'.
  std::swap(z_, next_z_);
  return beta;
}

void Runner::finish_segment(ActMode mode) {
  if (mode != ActMode::kExplore || !high_learns_) return;
  Timed timed(profiling_, profile_.high_update);
  // Lines 17-18: T^h = n T^l and r_h (Eq. 2).
  const bool violation = hierarchy_.env->scene().violation().any();
  const double r_h = segment_reward(segment_reward_, segment_steps_, violation, options_.r_vio);
  // Line 19: the D^h row (s^h_t, (o^[s], a^[s]), r_h, s^h_{t+T^h}) and the high level's update.
  Transition& t = high_transition_;
  t.observation = high_state_;
  t.action = high_executed_;
  t.reward = r_h;
  t.next_observation = std::span<const float>(z_).first(observation_size_);
  t.terminated = step_.terminated;
  t.truncated = step_.truncated;
  t.steps = options_.high_discount == HighDiscount::kPerStep ? segment_steps_ : 1;
  hierarchy_.high->observe(t);
  add_stats("high", hierarchy_.high->update());
}

void Runner::add_stats(const char* level, const UpdateStats& stats) {
  if (stats.updates == 0) return;
  for (const auto& [name, value] : stats.values) {
    if (!std::isfinite(value)) {
      throw DivergenceError(
          fmt::format("the {} level diverged: {}.{} = {} in training episode {}, "
                      "after {} low-level training steps",
                      level, level, name, value, training_episodes_, low_observed_));
    }
  }
  auto add = [this](std::string name, double value) {
    for (std::size_t i = 0; i < stat_sums_.size(); ++i) {
      if (stat_sums_[i].first == name) {
        stat_sums_[i].second += value;
        ++stat_counts_[i];
        return;
      }
    }
    stat_sums_.emplace_back(std::move(name), value);
    stat_counts_.push_back(1);
  };
  add(fmt::format("{}.updates", level), stats.updates);
  for (const auto& [name, value] : stats.values) add(fmt::format("{}.{}", level, name), value);
}

bool Runner::decide_at_segment_ends(const BootstrapBatch& batch,
                                    const nn::Matrix& next_observation) {
  end_rows_.clear();
  Timed timed(profiling_, profile_.bootstrap);
  for (std::size_t r = 0; r < batch.transitions.size(); ++r) {
    const auto row = static_cast<Eigen::Index>(r);
    if (batch.terminated(row, 0) == 0 && segment_ends_->ends(batch.transitions[r])) {
      end_rows_.push_back(row);
    }
  }
  if (end_rows_.empty()) return false;
  const auto n = static_cast<Eigen::Index>(end_rows_.size());
  end_states_.resize(n, static_cast<Eigen::Index>(observation_size_));
  for (Eigen::Index j = 0; j < n; ++j) {
    end_states_.row(j) =
        next_observation.row(end_rows_[j]).head(static_cast<Eigen::Index>(observation_size_));
  }
  high_target_->target_decide(end_states_, decisions_);
  return true;
}

void Runner::rewrite_next_observation(const BootstrapBatch& batch, nn::Matrix& next_observation) {
  if (!decide_at_segment_ends(batch, next_observation)) return;
  Timed timed(profiling_, profile_.bootstrap);
  const Guidance& guidance = *hierarchy_.guidance;
  for (std::size_t j = 0; j < end_rows_.size(); ++j) {
    const Eigen::Index row = end_rows_[j];
    const SceneSnapshot& scene =
        segment_ends_->scene(batch.transitions[static_cast<std::size_t>(row)]);
    // G' = Psi(pi^h_*(s')) at the bounds of s', encoded into z' = (s', G').
    guidance.action_space_into(scene, hook_space_);
    const auto values = decisions_.params.row(static_cast<Eigen::Index>(j));
    decision_values_.assign(values.data(), values.data() + values.size());
    high_map_.to_action(decisions_.option[j], decision_values_, hook_space_, hook_action_);
    guidance.build_into(hook_action_, scene, hook_guidance_);
    guidance.encode(hook_guidance_,
                    std::span<float>(next_observation.row(row).data(), next_observation.cols())
                        .subspan(observation_size_));
  }
}

void Runner::rewrite_next_value(const BootstrapBatch& batch, const nn::Matrix& next_observation,
                                nn::Matrix& next_value) {
  if (!decide_at_segment_ends(batch, next_observation)) return;
  // Skill-Critic: (1 - beta) Q_low'(z') + beta Q_high'(s', pi^h_*(s')), beta = 1 on these rows.
  for (std::size_t j = 0; j < end_rows_.size(); ++j) {
    next_value(end_rows_[j], 0) = decisions_.value(static_cast<Eigen::Index>(j), 0);
  }
}

void Runner::save_state(std::ostream& out) const {
  RunnerState state{.training_episodes = training_episodes_,
                    .low_observed = low_observed_,
                    .capacity = segment_ends_ ? segment_ends_->capacity() : 0,
                    .segment_ends = segment_ends_ ? segment_ends_->table(low_observed_)
                                                  : nn::MatrixR<double>(0, SegmentEnds::kColumns)};
  rl::write_state(state, out);
}

void Runner::load_state(std::istream& in) {
  RunnerState state{.capacity = segment_ends_ ? segment_ends_->capacity() : 0,
                    .segment_ends = nn::MatrixR<double>(0, SegmentEnds::kColumns)};
  rl::read_state(state, in, "runner state");
  if (segment_ends_) {
    try {
      segment_ends_->restore(state.segment_ends);
    } catch (const std::invalid_argument& e) {
      throw nn::ArchiveError("runner state", e.what());
    }
  }
  training_episodes_ = state.training_episodes;
  low_observed_ = state.low_observed;
  in_episode_ = false;
}

void Runner::save_episode_state(std::ostream& out) const {
  if (!in_episode_ || episode_mode_ != ActMode::kExplore) {
    throw std::logic_error("runner: save_episode_state() outside a training episode");
  }
  EpisodeProgress progress{.seed = episode_.seed,
                           .decisions = episode_.decisions,
                           .step = step_,
                           .z = z_,
                           .high_state = high_state_,
                           .segment_open = segment_open_,
                           .segment_steps = segment_steps_,
                           .segment_reward = segment_reward_,
                           .guidance = guidance_,
                           .high_executed = high_executed_,
                           .high_correction_active = high_correction_active_,
                           .stat_sums = stat_sums_,
                           .stat_counts = stat_counts_};
  write_episode_progress(std::move(progress), metrics_, out);
}

void Runner::load_episode_state(std::istream& in) {
  EpisodeProgress progress;
  progress.z.assign(z_.size(), 0.0f);
  progress.high_state.assign(high_state_.size(), 0.0f);
  read_episode_progress(in, progress, metrics_);
  episode_ = {};
  episode_.seed = progress.seed;
  episode_.decisions = progress.decisions;
  episode_mode_ = ActMode::kExplore;
  step_ = progress.step;
  z_ = std::move(progress.z);
  high_state_ = std::move(progress.high_state);
  segment_open_ = progress.segment_open;
  segment_steps_ = progress.segment_steps;
  segment_reward_ = progress.segment_reward;
  guidance_ = std::move(progress.guidance);
  high_executed_ = std::move(progress.high_executed);
  high_correction_active_ = progress.high_correction_active;
  stat_sums_ = std::move(progress.stat_sums);
  stat_counts_ = std::move(progress.stat_counts);
  in_episode_ = true;
}

namespace {

void save_policy(const Policy& policy, const std::filesystem::path& path) {
  std::ostringstream bytes(std::ios::binary);
  policy.save_state(bytes);
  write_file_atomically(path, bytes.str());
}

void load_policy(Policy& policy, const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the model file", path.string()));
  try {
    policy.load_state(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("{}: does not fit this config's policy: {}", path.string(), e.what()));
  }
}

}  // namespace

void Runner::save_model(const std::filesystem::path& dir) const {
  std::filesystem::create_directories(dir);
  if (hierarchy_.high && high_learns_) save_policy(*hierarchy_.high, dir / "high.state");
  if (low_learns_) save_policy(*hierarchy_.low, dir / "low.state");
}

void Runner::load_model(const std::filesystem::path& dir) {
  if (hierarchy_.high && high_learns_) load_policy(*hierarchy_.high, dir / "high.state");
  if (low_learns_) load_policy(*hierarchy_.low, dir / "low.state");
}

}  // namespace mthrl::runner
