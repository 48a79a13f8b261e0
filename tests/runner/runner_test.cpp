// The runner of Algorithm 1 on the real plugins: the Eq. 15 target of the low level, the
// hierarchy's transitions, and the run's determinism.

#include "mthrl/runner/runner.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/rl/off_policy_actor_critic.hpp"

namespace mthrl::runner {
namespace {

std::unique_ptr<Registry> load_plugins() {
  auto registry = std::make_unique<Registry>(
      Registry::Options{.plugin_dirs = {MTHRL_BINARY_DIR "/lib/mthrl/plugins"},
                        .use_environment = false,
                        .use_default_dir = false});
  for (const char* file : {"mthrl_env_highway.so", "mthrl_guidance_hybrid_quintic.so",
                           "mthrl_policy_td3.so", "mthrl_policy_pac.so"}) {
    registry->load(registry->search_path().front() / file);
  }
  return registry;
}

template <class T>
std::shared_ptr<T> make(const Registry& registry, PluginKind kind, const std::string& name,
                        const std::string& yaml) {
  return registry.create<T>(name, make_settings(*registry.find(kind, name).descriptor, yaml));
}

// A small, fast low level that trains from the 10th transition on.
constexpr const char* kTinyTd3 =
    "{actor: {hidden: [16]}, critic: {hidden: [16]}, batch_size: 32, buffer_size: 1000, "
    "train: {start: 10}}";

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
    return {.env = make<Env>(*registry, PluginKind::kEnv, "highway", "{duration: 10}"),
            .guidance = make<Guidance>(*registry, PluginKind::kGuidance, "hybrid_quintic", "{}"),
            .high = high,
            .low = make<Policy>(*registry, PluginKind::kPolicy, "td3", kTinyTd3)};
  }
};

// y of one batch of the low level after an episode of 100 steps with decisions every 4 steps,
// for the stub's current target choice.
struct TargetProbe {
  rl::OffPolicyActorCritic* low;
  rl::TaggedBatch batch;
  nn::Matrix y() {
    nn::Matrix out;
    low->compute_targets(batch, out);
    return out;
  }
};

TargetProbe probe(Runner& runner) {
  runner.run_episode(Runner::training_seed(3, 0), ActMode::kExplore);
  auto* low = dynamic_cast<rl::OffPolicyActorCritic*>(runner.hierarchy().low.get());
  return {low, low->sample_batch()};
}

TEST(Runner, TheLowTargetAtATerminationUsesTheGuidanceOfTheHighTargetPolicy) {
  Fixture f;
  Runner runner(f.hierarchy(), {.seed = 3, .n_max = 4});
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
    // Segments of 4 steps: transitions 3, 7, ... end one; the episode's last one (99) too.
    const std::int64_t seq = p.batch.sequence[r];
    const bool ends_segment = seq % 4 == 3 && p.batch.rows.terminated(row, 0) == 0;
    if (ends_segment) {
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
  Runner runner(f.hierarchy(), {.seed = 3, .n_max = 4, .low_bootstrap = LowBootstrap::kStored});
  TargetProbe p = probe(runner);
  f.high->target_option = 0;
  const nn::Matrix left = p.y();
  f.high->target_option = 2;
  EXPECT_EQ(left, p.y());
  EXPECT_EQ(f.high->decisions, 0);
}

TEST(Runner, SkillCriticsTargetTakesTheHighValueAtATermination) {
  Fixture f;
  Runner runner(f.hierarchy(), {.seed = 3, .n_max = 4, .low_bootstrap = LowBootstrap::kHighValue});
  TargetProbe p = probe(runner);
  f.high->target_value = 1000;
  const nn::Matrix y = p.y();
  const float gamma = 0.99f;  // td3's default
  for (std::size_t r = 0; r < p.batch.sequence.size(); ++r) {
    const auto row = static_cast<Eigen::Index>(r);
    if (p.batch.sequence[r] % 4 == 3 && p.batch.rows.terminated(row, 0) == 0) {
      EXPECT_FLOAT_EQ(y(row, 0), p.batch.rows.reward(row, 0) + gamma * 1000);
    }
  }
}

TEST(Runner, DecidesAtMostEveryNMaxStepsAndCountsTheEpisode) {
  Fixture f;
  Runner runner(f.hierarchy(), {.seed = 5, .n_max = 10});
  const EpisodeResult r = runner.run_episode(Runner::training_seed(5, 0), ActMode::kGreedy);
  EXPECT_EQ(r.metrics.steps, 100);  // 10 s at 0.1 s, unless it crashed first
  EXPECT_EQ(r.decisions, (r.metrics.steps + 9) / 10);
  EXPECT_GT(r.metrics.ds, 0);
  EXPECT_TRUE(r.losses.empty());  // greedy: nothing learned
}

TEST(Runner, TrainsBothLevelsOfMthrlH) {
  const auto registry = load_plugins();
  Hierarchy h{.env = make<Env>(*registry, PluginKind::kEnv, "highway", "{duration: 20}"),
              .guidance = make<Guidance>(*registry, PluginKind::kGuidance, "hybrid_quintic", "{}"),
              .high = make<Policy>(*registry, PluginKind::kPolicy, "pac",
                                   "{actor: {hidden: [16]}, critic: {hidden: [16]}, batch_size: 8, "
                                   "train: {start: 8}}"),
              .low = make<Policy>(*registry, PluginKind::kPolicy, "td3", kTinyTd3)};
  Runner runner(std::move(h), {.seed = 1, .n_max = 5});
  const EpisodeResult r = runner.run_episode(Runner::training_seed(1, 0), ActMode::kExplore);
  bool high = false, low = false;
  for (const auto& [name, value] : r.losses) {
    high = high || name == "high.critic_loss";
    low = low || name == "low.critic_loss";
  }
  EXPECT_TRUE(high) << "the high level never trained";
  EXPECT_TRUE(low) << "the low level never trained";
}

std::string model_bytes(const Runner& runner) {
  std::ostringstream out;
  runner.hierarchy().low->save_state(out);
  return out.str();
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
