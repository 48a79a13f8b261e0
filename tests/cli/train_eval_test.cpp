// `mthrl train` and `mthrl eval` as a user runs them: every method config trains briefly and its
// model evaluates; bad input is one line, exit status 2 and nothing on disk; the same seed gives
// the same run in two processes.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

using ::testing::HasSubstr;
using testing::HostRun;
using testing::lines;
using testing::read;
using testing::run_host;
using testing::shipped_config;
using ::testing::StartsWith;

constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;

// A bounded run: 2 episodes of at most 20 s, one validation of one episode after each.
const std::vector<std::string> kShort = {
    "--set", "runner.episodes=2",      "--set", "runner.eval_every=1",
    "--set", "runner.eval_episodes=1", "--set", "env.duration=20"};

HostRun train(const std::string& method, const std::filesystem::path& dir,
              std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"train", shipped_config(method), "--run-dir", dir.string()};
  args.insert(args.end(), kShort.begin(), kShort.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return run_host(args);
}

constexpr const char* kMetricColumns =
    "TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_C,TTC_T,TR_train,steps,time_s";

class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, TrainsBrieflyAndItsModelEvaluates) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  const HostRun trained = train(GetParam(), dir);
  ASSERT_EQ(trained.status, 0) << trained.err;
  EXPECT_EQ(trained.out, dir.string() + "\n");
  for (const char* file : {"config.yaml", "run.yaml", "progress.csv", "eval.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  const std::vector<std::string> progress = lines(read(dir / "progress.csv"));
  ASSERT_EQ(progress.size(), 3u);
  EXPECT_THAT(progress[0], StartsWith(std::string("episode,seed,total_steps,wall_s,decisions,") +
                                      kMetricColumns));
  EXPECT_EQ(lines(read(dir / "eval.csv")).size(), 3u);

  const std::filesystem::path out = testing::scratch_dir("test") / "out";
  const HostRun eval = run_host(
      {"eval", dir.string(), "--episodes", "2", "--out", out.string(), "--set", "env.duration=20"});
  ASSERT_EQ(eval.status, 0) << eval.err;
  EXPECT_THAT(eval.out, HasSubstr("| " + GetParam() + " |"));
  EXPECT_EQ(lines(read(out / "episodes.csv")).size(), 3u);
  EXPECT_THAT(read(out / "episodes.csv"),
              StartsWith(std::string("episode,seed,") + kMetricColumns));
  for (const char* file : {"steps.csv", "table.md", "table.csv", "table.tex"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Configs, EveryMethod,
                         ::testing::Values("ppo", "gen_h_rl", "class_hrl", "rl_pta", "mhrl_i",
                                           "skill_critic", "mthrl_h", "mthrl_hs"));

TEST(Eval, StepsRecordWhatTheSafetyModuleDid) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  ASSERT_EQ(train("mthrl_hs", dir).status, 0);
  const std::filesystem::path out = testing::scratch_dir("test") / "out";
  ASSERT_EQ(run_host({"eval", dir.string(), "--episodes", "1", "--out", out.string(), "--set",
                      "env.duration=20"})
                .status,
            0);
  const std::vector<std::string> steps = lines(read(out / "steps.csv"));
  ASSERT_GT(steps.size(), 1u);
  EXPECT_THAT(steps[0], ::testing::EndsWith(",K_h,K_l,high_corrected,low_corrected,safety_stop"));
  // Traffic surrounds the ego from the start, so K^l is positive on the first step.
  std::vector<std::string> cells;
  std::istringstream row(steps[1]);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  ASSERT_EQ(cells.size(), 19u);
  EXPECT_GT(std::stod(cells[15]), 0.0) << steps[1];
}

// The number of steps in a trace: its step objects each start with {"t":.
std::size_t trace_steps(const std::string& json) {
  std::size_t n = 0;
  for (std::size_t at = json.find("{\"t\":"); at != std::string::npos;
       at = json.find("{\"t\":", at + 1)) {
    ++n;
  }
  return n;
}

TEST(Eval, RecordsTheFirstEpisodesAsTraces) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  ASSERT_EQ(train("mthrl_hs", dir).status, 0);
  const std::filesystem::path out = testing::scratch_dir("test") / "out";
  const HostRun eval = run_host({"eval", dir.string(), "--episodes", "2", "--record", "1", "--out",
                                 out.string(), "--set", "env.duration=10"});
  ASSERT_EQ(eval.status, 0) << eval.err;
  EXPECT_FALSE(std::filesystem::exists(out / "traces" / "episode_1.json"));
  const std::string json = read(out / "traces" / "episode_0.json");
  EXPECT_THAT(json, StartsWith("{\"format\":\"mthrl-trace\",\"version\":1,"));
  // One step object per step of the episode (episodes.csv: episode, seed, ..., steps).
  const std::vector<std::string> rows = lines(read(out / "episodes.csv"));
  ASSERT_EQ(rows.size(), 3u);
  std::vector<std::string> header, row;
  std::istringstream h(rows[0]), r(rows[1]);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  for (std::string cell; std::getline(r, cell, ',');) row.push_back(cell);
  const auto steps = std::find(header.begin(), header.end(), "steps") - header.begin();
  EXPECT_EQ(trace_steps(json), std::stoul(row[static_cast<std::size_t>(steps)]));
  EXPECT_THAT(json, HasSubstr("\"path\":[["));  // the hierarchy's guidance is drawn
  EXPECT_EQ(run_host({"eval", dir.string(), "--record", "-1", "--out", out.string()}).status, 2);
}

TEST(Eval, ARuleConfigEvaluatesWithoutTraining) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path out = testing::scratch_dir("test") / "out";
  const HostRun eval = run_host({"eval", shipped_config("idm_stanley"), "--episodes", "2", "--out",
                                 out.string(), "--set", "env.duration=20"});
  ASSERT_EQ(eval.status, 0) << eval.err;
  EXPECT_THAT(eval.out, HasSubstr("| idm_stanley |"));
  EXPECT_EQ(lines(read(out / "episodes.csv")).size(), 3u);
}

// One line on stderr, exit status 2, and `path` not created.
void expect_refused(const HostRun& run, const std::string& message,
                    const std::filesystem::path& path) {
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr(message));
  EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_FALSE(std::filesystem::exists(path)) << path;
}

TEST(Eval, RefusesALearningConfigWithoutARun) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path out = testing::scratch_dir("test") / "out";
  expect_refused(run_host({"eval", shipped_config("mthrl_h"), "--out", out.string()}),
                 "its policies learn; train it first", out);
}

TEST(Eval, RefusesADirectoryThatIsNotARun) {
  const std::filesystem::path dir = testing::scratch_dir("not-a-run");
  expect_refused(run_host({"eval", dir.string()}), "not a run directory (no run.yaml)",
                 dir / "test");
}

TEST(Eval, RefusesAModelThatDoesNotFitTheConfig) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  ASSERT_EQ(train("mhrl_i", dir).status, 0);
  const std::filesystem::path out = testing::scratch_dir("test") / "out";
  expect_refused(
      run_host({"eval", dir.string(), "--out", out.string(), "--set", "low.actor.hidden=[8]"}),
      "low.state: does not fit this config's policy", out);
}

TEST(Eval, ModelBestTestsTheBestValidatedPolicyIntoTestBest) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  ASSERT_EQ(train("mthrl_h", dir).status, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "model-best" / "validation.yaml"));
  const HostRun eval = run_host(
      {"eval", dir.string(), "--model", "best", "--episodes", "2", "--set", "env.duration=20"});
  ASSERT_EQ(eval.status, 0) << eval.err;
  EXPECT_EQ(lines(read(dir / "test-best" / "episodes.csv")).size(), 3u);
  EXPECT_FALSE(std::filesystem::exists(dir / "test"));
  // A run without one (trained by an older mthrl) is refused with the reason, as is a config.
  std::filesystem::remove_all(dir / "model-best");
  const std::filesystem::path out = testing::scratch_dir("test") / "out";
  expect_refused(run_host({"eval", dir.string(), "--model", "best", "--out", out.string()}),
                 "model-best: no best-validated model", out);
  expect_refused(
      run_host({"eval", shipped_config("idm_stanley"), "--model", "best", "--out", out.string()}),
      "--model best: evaluate a run directory", out);
}

TEST(Train, AConfigErrorWritesNothing) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  expect_refused(train("mthrl_h", dir, {"--set", "runner.n_mx=3"}),
                 "runner.n_mx: unknown key for the runner; did you mean 'n_max'?", dir);
}

TEST(Train, NeverWritesIntoAnExistingRun) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  testing::write_file(dir / "progress.csv", "mine\n");
  const HostRun run = train("mthrl_h", dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("already exists and is not empty"));
  EXPECT_EQ(read(dir / "progress.csv"), "mine\n");
}

// progress.csv without its wall_s column (the only one that may differ between runs).
std::string without_wall_time(const std::string& csv) {
  std::string out;
  for (const std::string& line : lines(csv)) {
    std::vector<std::string> cells;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    cells.erase(cells.begin() + 3);  // episode,seed,total_steps,wall_s,...
    for (const std::string& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

TEST(Train, TheSameSeedGivesTheSameRunInTwoProcesses) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path a = testing::scratch_dir("a") / "run";
  const std::filesystem::path b = testing::scratch_dir("b") / "run";
  const std::filesystem::path c = testing::scratch_dir("c") / "run";
  ASSERT_EQ(train("mthrl_h", a).status, 0);
  ASSERT_EQ(train("mthrl_h", b).status, 0);
  ASSERT_EQ(train("mthrl_h", c, {"--set", "runner.seed=1"}).status, 0);
  EXPECT_EQ(without_wall_time(read(a / "progress.csv")),
            without_wall_time(read(b / "progress.csv")));
  EXPECT_EQ(read(a / "model" / "low.state"), read(b / "model" / "low.state"));
  EXPECT_EQ(read(a / "model" / "high.state"), read(b / "model" / "high.state"));
  EXPECT_NE(read(a / "model" / "low.state"), read(c / "model" / "low.state"));
}

// Table III: a model trained on highway evaluates on highD-format data (here a synthetic export)
// with --env highd, into RUN_DIR/test-highd; a malformed recording is bad input naming the file,
// row and column, which `mthrl validate` (loading nothing) does not read.
TEST(Eval, OnHighdReplayWithEnvHighd) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path data = testing::scratch_dir("data");
  ASSERT_EQ(run_host({"export-highd", "--out", data.string(), "--duration", "30"}).status, 0);
  const std::filesystem::path dir = testing::scratch_dir("run") / "run";
  ASSERT_EQ(train("ppo", dir).status, 0);
  const HostRun eval = run_host({"eval", dir.string(), "--env", "highd", "--set",
                                 "env.path=" + data.string(), "--episodes", "2"});
  ASSERT_EQ(eval.status, 0) << eval.err;
  EXPECT_THAT(eval.out, HasSubstr("| ppo |"));
  const std::string episodes = read(dir / "test-highd" / "episodes.csv");
  EXPECT_THAT(episodes, StartsWith(std::string("episode,seed,") + kMetricColumns));
  EXPECT_THAT(episodes, HasSubstr(",TR_100s,TLC_100s,collisions_100s\n"));
  EXPECT_FALSE(std::filesystem::exists(dir / "test"));

  std::string tracks = read(data / "01_tracks.csv");
  tracks.replace(tracks.find("\n", tracks.find("\n") + 1) - 1, 1, "9");  // row 2's laneId
  std::ofstream(data / "01_tracks.csv") << tracks;
  const std::string env = "env={plugin: highd, path: " + data.string() + "}";
  EXPECT_EQ(run_host({"validate", shipped_config("idm_stanley"), "--set", env}).status, 0);
  const HostRun bad = run_host({"eval", shipped_config("idm_stanley"), "--env", "highd", "--set",
                                "env.path=" + data.string(), "--out", (dir / "bad").string()});
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("01_tracks.csv: row 2, column 25: laneId 9"));
}

}  // namespace
}  // namespace mthrl
