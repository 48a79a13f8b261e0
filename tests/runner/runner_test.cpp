// The runner of Algorithm 1 on the real plugins: the Eq. 15 target of the low level, the
// hierarchy's transitions, and the run's determinism.

#include "mthrl/runner/runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/rl/off_policy_actor_critic.hpp"
#include "support/plugins.hpp"

namespace mthrl::runner {
namespace {

std::unique_ptr<Registry> load_plugins() {
  return testing::load_plugins({"mthrl_env_highway.so", "mthrl_guidance_hybrid_quintic.so",
                                "mthrl_policy_td3.so", "mthrl_policy_pac.so",
                                "mthrl_safety_apf.so"});
}

// A small, fast low level that trains from the 10th transition on; DDPG's target has no
// smoothing noise, so two target computations on one batch differ only where the hook acts.
constexpr const char* kTinyTd3 =
    "{mode: ddpg, actor: {hidden: [16]}, critic: {hidden: [16]}, batch_size: 32, "
    "buffer_size: 1000, train: {start: 10}}";

// A high level that always keeps its lane at mid distance, and whose TARGET policy picks
// whatever the test says: it makes the Eq. 15 target observable.
class StubHigh : public Policy, public TargetPolicy {
 public:
  void setup(const PolicySetup& setup) override { setup_ = setup; }
  void act(std::span<const float>, ActMode, PolicyOutput& out) override {
    out.option = 1;
    out.params.assign(setup_.option_params.size(), 0.0);
    out.mean_params = out.params;
    out.q_values.assign(static_cast<std::size_t>(setup_.options), 0.0);
  }
  void target_decide(const nn::Matrix& observations, TargetDecisions& out) override {
    ++decisions;
    out.option.assign(static_cast<std::size_t>(observations.rows()), target_option);
    out.params.setConstant(observations.rows(), setup_.options, target_param);
    out.value.setConstant(observations.rows(), 1, target_value);
  }

  int target_option = 1;
  float target_param = 0;
  float target_value = 0;
  int decisions = 0;

 private:
  PolicySetup setup_;
};

struct Fixture {
  std::unique_ptr<Registry> registry = load_plugins();
  std::shared_ptr<StubHigh> high = std::make_shared<StubHigh>();
  Hierarchy hierarchy() const {
    return {.env = testing::make<Env>(*registry, "highway", "{duration: 10}"),
            .guidance = testing::make<Guidance>(*registry, "hybrid_quintic", "{}"),
            .high = high,
            .low = testing::make<Policy>(*registry, "td3", kTinyTd3)};
  }
};

constexpr int kNMax = 4;

// y of one batch of the low level after training episodes with decisions every kNMax steps, for
// the stub's current target choice, and which transitions ended a segment.
struct TargetProbe {
  rl::OffPolicyActorCritic* low;
  rl::TaggedBatch batch;
  std::set<std::int64_t> segment_ends;  // without a terminal state
  nn::Matrix y() {
    nn::Matrix out;
    low->compute_targets(batch, out);
    return out;
  }
  bool ends(std::size_t r) const { return segment_ends.count(batch.sequence[r]) > 0; }
};

TargetProbe probe(Runner& runner) {
  TargetProbe p;
  std::int64_t first = 0;
  for (int k = 0; first < 60; ++k) {
    const EpisodeResult r = runner.run_episode(Runner::training_seed(3, k), ActMode::kExplore);
    // Segments restart with each episode; its last step ends one too unless it was terminal.
    for (std::int64_t i = kNMax - 1; i < r.metrics.steps - 1; i += kNMax)
      p.segment_ends.insert(first + i);
    if (r.metrics.cr_episode == 0 && r.metrics.time_s >= 10 - 1e-9) {
      p.segment_ends.insert(first + r.metrics.steps - 1);  // truncated: a bootstrapped end
    }
    first += r.metrics.steps;
  }
  p.low = dynamic_cast<rl::OffPolicyActorCritic*>(runner.hierarchy().low.get());
  p.batch = p.low->sample_batch();
  return p;
}

TEST(Runner, TheLowTargetAtATerminationUsesTheGuidanceOfTheHighTargetPolicy) {
  Fixture f;
  Runner runner(f.hierarchy(), {.seed = 3, .n_max = kNMax});
  TargetProbe p = probe(runner);
  f.high->target_option = 0;  // left, shortest
  f.high->target_param = -1;
  const nn::Matrix left = p.y();
  f.high->target_option = 2;  // right, longest
  f.high->target_param = 1;
  const nn::Matrix right = p.y();
  int ends = 0, inner = 0;
  for (std::size_t r = 0; r < p.batch.sequence.size(); ++r) {
    const auto row = static_cast<Eigen::Index>(r);
    const std::int64_t seq = p.batch.sequence[r];
    if (p.ends(r)) {
      ++ends;
      EXPECT_NE(left(row, 0), right(row, 0)) << "transition " << seq;
    } else {
      ++inner;
      EXPECT_EQ(left(row, 0), right(row, 0)) << "transition " << seq;
    }
  }
  EXPECT_GT(ends, 0);
  EXPECT_GT(inner, 0);
  EXPECT_GT(f.high->decisions, 0);
}

TEST(Runner, TheStoredNextStateIsKeptWhenAskedTo) {
  Fixture f;
  Runner runner(f.hierarchy(), {.seed = 3, .n_max = kNMax, .low_bootstrap = LowBootstrap::kStored});
  TargetProbe p = probe(runner);
  f.high->target_option = 0;
  const nn::Matrix left = p.y();
  f.high->target_option = 2;
  EXPECT_EQ(left, p.y());
  EXPECT_EQ(f.high->decisions, 0);
}

TEST(Runner, SkillCriticsTargetTakesTheHighValueAtATermination) {
  Fixture f;
  Runner runner(f.hierarchy(),
                {.seed = 3, .n_max = kNMax, .low_bootstrap = LowBootstrap::kHighValue});
  TargetProbe p = probe(runner);
  f.high->target_value = 1000;
  const nn::Matrix y = p.y();
  const float gamma = 0.99f;  // td3's default
  int ends = 0;
  for (std::size_t r = 0; r < p.batch.sequence.size(); ++r) {
    const auto row = static_cast<Eigen::Index>(r);
    if (p.ends(r)) {
      ++ends;
      EXPECT_FLOAT_EQ(y(row, 0), p.batch.rows.reward(row, 0) + gamma * 1000);
    } else {
      EXPECT_LT(y(row, 0), 100);  // the low critic's own value, far from the stub's
    }
  }
  EXPECT_GT(ends, 0);
}

TEST(Runner, DecidesAtMostEveryNMaxStepsAndCountsTheEpisode) {
  Fixture f;
  Runner runner(f.hierarchy(), {.seed = 5, .n_max = 2});
  const EpisodeResult r = runner.run_episode(Runner::training_seed(5, 0), ActMode::kGreedy);
  ASSERT_GT(r.metrics.steps, 2);
  EXPECT_EQ(r.decisions, (r.metrics.steps + 1) / 2);
  EXPECT_GT(r.metrics.ds, 0);
  EXPECT_TRUE(r.losses.empty());  // greedy: nothing learned
}

TEST(Runner, TrainsBothLevelsOfMthrlH) {
  const auto registry = load_plugins();
  Hierarchy h{.env = testing::make<Env>(*registry, "highway", "{duration: 20}"),
              .guidance = testing::make<Guidance>(*registry, "hybrid_quintic", "{}"),
              .high = testing::make<Policy>(
                  *registry, "pac",
                  "{actor: {hidden: [16]}, critic: {hidden: [16]}, batch_size: 8, "
                  "train: {start: 8}}"),
              .low = testing::make<Policy>(*registry, "td3", kTinyTd3)};
  Runner runner(std::move(h), {.seed = 1, .n_max = 5});
  // Episodes of warm-up actions are short (they leave the road): enough of them for both
  // warm-ups (8 decisions, 10 low-level steps).
  bool high = false, low = false;
  for (int k = 0; k < 10 && !(high && low); ++k) {
    const EpisodeResult r = runner.run_episode(Runner::training_seed(1, k), ActMode::kExplore);
    for (const auto& [name, value] : r.losses) {
      high = high || name == "high.critic_loss";
      low = low || name == "low.critic_loss";
    }
  }
  EXPECT_TRUE(high) << "the high level never trained";
  EXPECT_TRUE(low) << "the low level never trained";
}

// A safety module whose every call is visible: the high correction always switches to a lane
// change (left, or right from the leftmost lane) at its shortest distance, the low correction
// brakes straight ahead, and the assessment terminates every second step with a fixed risk term.
class StubSafety : public Safety {
 public:
  void risk_into(const MotionGuidance&, const DrivingScene&, RiskReport& out) const override {
    out = {};
  }
  void begin_episode(std::int64_t episode, ActMode mode) override {
    episodes.emplace_back(episode, mode);
  }
  void correct_high(const HighCorrectionInput& in, HighCorrection& out) override {
    ++high_calls;
    seen_q = in.selected.q_values.size();
    std::vector<double> shortest(in.selected.mean_params.size(), -1.0);
    out.active = true;
    in.to_action(in.scene.ego().lane > 0 ? 0 : 2, shortest, out.action);
  }
  bool correct_low(const LowCorrectionInput& in, std::span<double> action) override {
    ++low_calls;
    had_value = in.action_value != nullptr;
    action[0] = 0.0;   // steering
    action[1] = -1.0;  // acceleration
    return true;
  }
  SafetyAssessment assess(const DrivingScene&, const MotionGuidance* g, bool active) override {
    guided = g != nullptr;
    all_active = all_active && active;
    return {.terminate = ++steps % 2 == 0, .reward = -0.5};
  }

  int high_calls = 0, low_calls = 0, steps = 0;
  std::size_t seen_q = 0;
  bool had_value = false, guided = false, all_active = true;
  std::vector<std::pair<std::int64_t, ActMode>> episodes;
};

TEST(Runner, CallsTheSafetyModuleAtTheThreePlacesOfAlgorithm1) {
  Fixture f;
  auto safety = std::make_shared<StubSafety>();
  Hierarchy h = f.hierarchy();
  h.safety = safety;
  Runner runner(std::move(h), {.seed = 4, .n_max = 10});
  const EpisodeResult r = runner.run_episode(Runner::training_seed(4, 0), ActMode::kExplore);
  // C every second step ends the segments before n_max.
  EXPECT_EQ(r.decisions, (r.metrics.steps + 1) / 2);
  EXPECT_EQ(safety->high_calls, r.decisions);
  EXPECT_EQ(safety->low_calls, r.metrics.steps);
  EXPECT_EQ(safety->seen_q, 3u);
  EXPECT_TRUE(safety->had_value);  // td3 answers Q(z, a)
  EXPECT_TRUE(safety->guided);
  EXPECT_TRUE(safety->all_active);
  // The corrected low action is what was executed, and the K terms are in the training reward.
  EXPECT_DOUBLE_EQ(r.metrics.as, 0.0);
  EXPECT_DOUBLE_EQ(r.metrics.aa, 1.0);
  EXPECT_NEAR(r.metrics.tr_train, r.metrics.tr - 0.5 * 0.1 * r.metrics.steps, 1e-9);
  runner.run_episode(Runner::validation_seed(4, 0), ActMode::kGreedy);
  ASSERT_EQ(safety->episodes.size(), 2u);
  EXPECT_EQ(safety->episodes[0], std::pair(std::int64_t{0}, ActMode::kExplore));
  EXPECT_EQ(safety->episodes[1], std::pair(std::int64_t{1}, ActMode::kGreedy));
}

TEST(Runner, StoresTheCorrectedHighActionInDh) {
  Fixture f;
  auto safety = std::make_shared<StubSafety>();
  // A high level that records what D^h gets.
  class Recording : public StubHigh {
   public:
    void observe(const Transition& t) override { options.push_back(t.action.option); }
    bool learns() const override { return true; }
    std::vector<int> options;
  };
  auto high = std::make_shared<Recording>();
  Hierarchy h = f.hierarchy();
  h.high = high;
  h.safety = safety;
  Runner runner(std::move(h), {.seed = 4, .n_max = 10});
  runner.run_episode(Runner::training_seed(4, 0), ActMode::kExplore);
  ASSERT_FALSE(high->options.empty());
  // The stub selects keep (1); D^h stores the lane change that the correction executed.
  for (int o : high->options) EXPECT_TRUE(o == 0 || o == 2) << o;
}

// The APF module at eta 0.9 from the start and a threshold that every risk reaches: the steps
// of one training episode, as the metrics record them.
struct ApfEpisode {
  EpisodeResult result;
  std::vector<metrics::SafetyRecord> steps;
};

ApfEpisode apf_episode(const std::string& settings) {
  Fixture f;
  Hierarchy h = f.hierarchy();
  h.safety = testing::make<Safety>(*f.registry, "apf",
                                   "{threshold: 1.0e-9, eta: {initial: 0.9}, " + settings + "}");
  Runner runner(std::move(h), {.episodes = 10, .seed = 4, .n_max = kNMax});
  ApfEpisode e;
  runner.set_step_sink([&](const metrics::StepSample& s) { e.steps.push_back(s.safety); });
  e.result = runner.run_episode(Runner::training_seed(4, 0), ActMode::kExplore);
  return e;
}

TEST(Runner, TheApfModuleCorrectsEveryRiskyDecisionAndStep) {
  const ApfEpisode e = apf_episode("");
  ASSERT_FALSE(e.steps.empty());
  EXPECT_EQ(e.result.metrics.high_corrected, 1.0);
  // Every step with a neighbour in range is risky at this threshold.
  EXPECT_GT(e.result.metrics.low_corrected, 0.9);
  EXPECT_GT(e.result.metrics.k_low, 0.0);
  // C never fires while the high correction acts, so the segments run to n_max.
  EXPECT_EQ(e.result.metrics.safety_stops, 0.0);
  EXPECT_EQ(e.result.decisions, (e.result.metrics.steps + kNMax - 1) / kNMax);
  for (const metrics::SafetyRecord& s : e.steps) EXPECT_TRUE(s.high_corrected);
  // The K terms of R_s are in the training reward only.
  EXPECT_LT(e.result.metrics.tr_train, e.result.metrics.tr);
}

TEST(Runner, WithoutTheHighCorrectionTheApfTerminationShortensSegments) {
  const ApfEpisode e = apf_episode("high_correction: false, low_correction: false");
  ASSERT_FALSE(e.steps.empty());
  EXPECT_EQ(e.result.metrics.high_corrected, 0.0);
  EXPECT_EQ(e.result.metrics.low_corrected, 0.0);
  EXPECT_GT(e.result.metrics.safety_stops, 0.0);
  EXPECT_GT(e.result.decisions, (e.result.metrics.steps + kNMax - 1) / kNMax);
  std::int64_t stops = 0;
  for (const metrics::SafetyRecord& s : e.steps) stops += s.stop ? 1 : 0;
  EXPECT_EQ(static_cast<double>(stops), e.result.metrics.safety_stops);
}

std::string model_bytes(const Runner& runner) {
  std::ostringstream out;
  runner.hierarchy().low->save_state(out);
  return out.str();
}

// training_reward - scoring_reward of every step of one greedy episode (no learning, so the
// shaping cannot change what the policies do), and what the guidance tracking term should be at
// the guidance the step left.
struct ShapingProbe {
  std::vector<double> added, expected_tracking, accelerations;
  bool ended_early = false;  // before the env's 10 s: by a violation (there is no safety module)
};

// One greedy episode's shaping terms, after `trained` training episodes.
ShapingProbe shaping_probe(const Shaping& shaping, int trained = 0) {
  Fixture f;
  RunnerOptions options{.seed = 4, .n_max = kNMax};
  options.shaping = shaping;
  Runner runner(f.hierarchy(), options);
  for (int k = 0; k < trained; ++k)
    runner.run_episode(Runner::training_seed(4, k), ActMode::kExplore);
  ShapingProbe probe;
  runner.set_step_sink([&](const metrics::StepSample& s) {
    probe.added.push_back(s.training_reward - s.scoring_reward);
    probe.expected_tracking.push_back(-shaping.guidance_tracking *
                                      lateral_tracking_error(*runner.current_guidance()));
    probe.accelerations.push_back(s.acceleration);
  });
  const EpisodeResult r = runner.run_episode(Runner::training_seed(4, 0), ActMode::kGreedy);
  probe.ended_early = r.metrics.time_s < 10 - 1e-9;
  return probe;
}

TEST(Runner, TheViolationTermIsAddedAtTheViolatingStepOnly) {
  const ShapingProbe p = shaping_probe({.violation = -40});
  ASSERT_TRUE(p.ended_early);  // this seed's untrained low level leaves the road
  for (std::size_t i = 0; i + 1 < p.added.size(); ++i) EXPECT_EQ(p.added[i], 0.0) << i;
  EXPECT_NEAR(p.added.back(), -40.0, 1e-12);
}

TEST(Runner, TheGuidanceTrackingTermIsInTheTrainingRewardOnly) {
  const ShapingProbe none = shaping_probe({}), some = shaping_probe({.guidance_tracking = 0.5});
  ASSERT_FALSE(none.added.empty());
  ASSERT_EQ(some.added.size(), none.added.size());
  for (double d : none.added) EXPECT_EQ(d, 0.0);  // the paper's reward, exactly
  double total = 0;
  for (std::size_t i = 0; i < some.added.size(); ++i) {
    EXPECT_NEAR(some.added[i], some.expected_tracking[i], 1e-12) << "step " << i;
    EXPECT_LE(some.added[i], 0.0);
    total += some.added[i];
  }
  EXPECT_LT(total, 0.0);  // the ego is off its path somewhere in the episode
}

TEST(Runner, TheAccelerationRefundIsInTheTrainingRewardOnly) {
  const ShapingProbe p = shaping_probe({.acceleration_refund = 0.3});
  ASSERT_FALSE(p.added.empty());
  double total = 0;
  for (std::size_t i = 0; i < p.added.size(); ++i) {
    EXPECT_NEAR(p.added[i], 0.3 * std::abs(p.accelerations[i]), 1e-12) << "step " << i;
    total += p.added[i];
  }
  EXPECT_GT(total, 0.0);  // the untrained low level accelerates somewhere
}

TEST(Runner, TheRefundFadesWithTheTrainingEpisodesBegun) {
  // After 1 of a 4-episode fade, a greedy episode earns 3/4 of the refund; after 4, none.
  const ShapingProbe part =
      shaping_probe({.acceleration_refund = 0.3, .acceleration_refund_fade = 4}, 1);
  ASSERT_FALSE(part.added.empty());
  double total = 0;
  for (std::size_t i = 0; i < part.added.size(); ++i) {
    EXPECT_NEAR(part.added[i], 0.225 * std::abs(part.accelerations[i]), 1e-12) << "step " << i;
    total += part.added[i];
  }
  EXPECT_GT(total, 0.0);
  const ShapingProbe spent =
      shaping_probe({.acceleration_refund = 0.3, .acceleration_refund_fade = 4}, 4);
  for (double d : spent.added) EXPECT_EQ(d, 0.0);
}

TEST(Runner, TheSameSeedGivesTheSameRun) {
  Fixture a, b;
  Runner first(a.hierarchy(), {.seed = 9, .n_max = 3});
  Runner second(b.hierarchy(), {.seed = 9, .n_max = 3});
  for (int k = 0; k < 2; ++k) {
    const EpisodeResult x = first.run_episode(Runner::training_seed(9, k), ActMode::kExplore);
    const EpisodeResult y = second.run_episode(Runner::training_seed(9, k), ActMode::kExplore);
    EXPECT_EQ(x.metrics.tr, y.metrics.tr);
    EXPECT_EQ(x.metrics.steps, y.metrics.steps);
    EXPECT_EQ(x.losses, y.losses);
  }
  EXPECT_EQ(model_bytes(first), model_bytes(second));
}

TEST(Runner, SeedSetsAreDisjoint) {
  for (std::int64_t k = 0; k < 100; ++k) {
    EXPECT_EQ(Runner::training_seed(1, k) >> 62, 2u);
    EXPECT_EQ(Runner::validation_seed(1, k) >> 62, 3u);
    EXPECT_LT(Runner::test_seed(0, k), std::uint64_t{1} << 62);
  }
  EXPECT_NE(Runner::training_seed(1, 0), Runner::training_seed(1, 1));
  EXPECT_NE(Runner::training_seed(1, 0), Runner::training_seed(2, 0));
}

}  // namespace
}  // namespace mthrl::runner
