// One number for a whole short MTHRL-H training run: the FNV-1a hash of every episode's metrics
// and update values and of both learners' final state, after both levels have trained. A change
// that alters any number of a run alters it. It is compared with the checked-in expected_hash.txt
// in the portable build (the `determinism` preset); other builds (-march=native, FMA contraction)
// compute other numbers, so there the test only checks that the hash is reproducible within the
// process.
//
// When a change is meant to alter the numbers, update the expected hash with
//   tools/update-determinism-hash.sh

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/hash/fnv1a.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/runner.hpp"

namespace mthrl::runner {
namespace {

std::uint64_t hash_value(double v, std::uint64_t h) { return hash::fnv1a(&v, sizeof v, h); }

struct RunHash {
  std::uint64_t hash = 0;
  bool high_trained = false, low_trained = false;
};

// Episodes of MTHRL-H at the prototype sizes, both levels training early, until both have.
RunHash run_hash() {
  Registry registry(Registry::Options{.plugin_dirs = {MTHRL_BINARY_DIR "/lib/mthrl/plugins"},
                                      .use_environment = false,
                                      .use_default_dir = false});
  registry.discover();
  const ExperimentConfig c = validate_experiment(
      compose_config(std::filesystem::path(MTHRL_SOURCE_DIR) / "configs" / "mthrl_h.yaml",
                     {"env.duration=20", "low.train.start=32", "high.train.start=4",
                      "high.batch_size=4", "runner.seed=7"}),
      registry);
  Runner runner(make_hierarchy(c, registry), read_runner_options(c.runner));
  RunHash out;
  std::uint64_t h = hash::kFnv1aBasis;
  for (int k = 0; k < 20 && !(out.high_trained && out.low_trained); ++k) {
    const EpisodeResult r = runner.run_episode(Runner::training_seed(7, k), ActMode::kExplore);
    for (metrics::Metric m : metrics::kEpisodeColumns) h = hash_value(r.metrics.value(m), h);
    for (const auto& [name, value] : r.losses) {
      h = hash_value(value, hash::fnv1a(name, h));
      out.high_trained = out.high_trained || name == "high.updates";
      out.low_trained = out.low_trained || name == "low.updates";
    }
  }
  for (const Policy* p : {runner.hierarchy().high.get(), runner.hierarchy().low.get()}) {
    std::ostringstream state;
    p->save_state(state);
    h = hash::fnv1a(state.str(), h);
  }
  out.hash = h;
  return out;
}

std::string hex(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

TEST(Determinism, AShortMthrlHRunHasTheCheckedInHash) {
  const RunHash run = run_hash();
  EXPECT_TRUE(run.high_trained && run.low_trained) << "the run must train both levels";
  const std::string actual = hex(run.hash);
  if (const char* out = std::getenv("MTHRL_WRITE_DETERMINISM_HASH")) {
    std::ofstream(out) << actual << "\n";
  }
  EXPECT_EQ(actual, hex(run_hash().hash)) << "the same run twice in one process differs";
  if (!MTHRL_PORTABLE_NUMERICS) {
    GTEST_SKIP() << "hash " << actual
                 << ": compared only in the portable build (cmake --workflow --preset "
                    "determinism)";
  }
  std::ifstream in(std::filesystem::path(MTHRL_SOURCE_DIR) / "tests" / "determinism" /
                   "expected_hash.txt");
  std::string expected;
  in >> expected;
  EXPECT_EQ(actual, expected) << "the numbers of a run changed; if that is meant, run "
                                 "tools/update-determinism-hash.sh and commit the new hash";
}

}  // namespace
}  // namespace mthrl::runner
