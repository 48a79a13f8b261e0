// `mthrl sweep` as a user runs it: bad sweep files are refused before any run starts; local
// workers, a Slurm array (--list, --index, --aggregate) and mpirun give the aggregate of a serial
// run byte for byte; a sweep killed mid-run finishes on a re-run without redoing finished runs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::HostRun;
using testing::lines;
using testing::read_file;
using testing::run_host;
using testing::shipped_config;
using testing::start_host;
using ::testing::StartsWith;

constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;

// 2 methods x 2 seeds, each trained for 2 episodes of at most 10 s and tested on 2.
std::string small_sweep(int episodes = 2) {
  return fmt::format(
      "configs: [{}, {}]\nseeds: [0, 1]\n"
      "set: [runner.episodes={}, runner.eval_every=0, env.duration=10]\n"
      "eval: {{episodes: 2, set: [env.duration=10]}}\n",
      shipped_config("mthrl_h"), shipped_config("ppo"), episodes);
}

fs::path sweep_file(const std::string& text) {
  return testing::write_file(testing::scratch_dir("sweep") / "sweep.yaml", text);
}

HostRun sweep(const fs::path& file, const fs::path& out, std::vector<std::string> extra = {},
              const std::vector<std::string>& launcher = {}) {
  std::vector<std::string> args = {"sweep", file.string(), "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_host(args, launcher);
}

// The directories under out/runs/, by name.
std::vector<std::string> run_dirs(const fs::path& out) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(out / "runs")) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Sweep, AnUnknownKeyIsRefusedOnOneLineBeforeAnyRun) {
  const fs::path file = sweep_file("configs: [" + shipped_config("ppo") + "]\nseedz: [0]\n");
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const HostRun run = sweep(file, out);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: config error: " + file.string() +
                         ":2:1: seedz: unknown key of a sweep file; did you mean 'seeds'?\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Sweep, AnOverrideThatFailsValidationIsRefusedAtItsPlaceBeforeAnyRun) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file =
      sweep_file("configs: [" + shipped_config("mthrl_h") + ", " + shipped_config("ppo") +
                 "]\nseeds: [0]\nset: [runner.episodes=1, runner.n_max=0]\n");
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const HostRun run = sweep(file, out);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: config error: " + file.string() +
                         ":3:26: runner.n_max: must be >= 1, got 0 (in the run mthrl_h, seed 0)\n");
  EXPECT_FALSE(fs::exists(out));

  const HostRun eval = sweep(sweep_file("configs: [" + shipped_config("ppo") +
                                        "]\nseeds: [0]\neval: {set: [env.lanez=3]}\n"),
                             out);
  EXPECT_EQ(eval.status, 2);
  EXPECT_THAT(eval.err, HasSubstr(":3:14: env.lanez: unknown key for env plugin 'highway'; did "
                                  "you mean 'lanes'?"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(Sweep, WorkersAndASlurmArrayAggregateExactlyAsASerialRun) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file = sweep_file(small_sweep());
  const fs::path serial = testing::scratch_dir("serial") / "sweep";
  const HostRun one = sweep(file, serial, {"--workers", "1"});
  ASSERT_EQ(one.status, 0) << one.err;
  const std::string table = read_file(serial / "aggregate.md");
  const std::string csv = read_file(serial / "aggregate.csv");
  EXPECT_THAT(one.out, HasSubstr(table));
  EXPECT_THAT(table, HasSubstr("| mthrl_h |"));
  EXPECT_THAT(table, HasSubstr("| ppo |"));
  EXPECT_THAT(table, HasSubstr("Runs: 4 of 4 complete: mthrl_h (seeds 0, 1: 4 test episodes); "
                               "ppo (seeds 0, 1: 4 test episodes)."));
  const std::vector<std::string> rows = lines(csv);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "stat,method,TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_T,TTC_C");
  EXPECT_THAT(rows[1], StartsWith("pooled,mthrl_h,"));
  EXPECT_THAT(rows[4], StartsWith("seed_means,ppo,"));
  // Every run directory is complete and records its build.
  const std::vector<std::string> dirs = run_dirs(serial);
  ASSERT_EQ(dirs.size(), 4u);
  for (const std::string& dir : dirs) {
    EXPECT_THAT(read_file(serial / "runs" / dir / "sweep-run.yaml"), HasSubstr("\nbuild: \""));
    EXPECT_TRUE(fs::exists(serial / "runs" / dir / "test" / "episodes.csv"));
  }
  EXPECT_THAT(dirs[0], StartsWith("mthrl_h-s0-"));

  const fs::path parallel = testing::scratch_dir("parallel") / "sweep";
  const HostRun two = sweep(file, parallel, {"--workers", "2"});
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(read_file(parallel / "aggregate.md"), table);
  EXPECT_EQ(read_file(parallel / "aggregate.csv"), csv);
  EXPECT_EQ(run_dirs(parallel), dirs);

  const fs::path array = testing::scratch_dir("array") / "sweep";
  const HostRun listed = sweep(file, array, {"--list"});
  ASSERT_EQ(listed.status, 0) << listed.err;
  ASSERT_EQ(lines(listed.out).size(), 4u);
  EXPECT_EQ(lines(listed.out)[0], "0\t" + dirs[0] + "\tpending");
  for (int index = 3; index >= 0; --index) {
    const HostRun task = sweep(file, array, {"--index", std::to_string(index)});
    ASSERT_EQ(task.status, 0) << task.err;
  }
  EXPECT_EQ(lines(sweep(file, array, {"--list"}).out)[0], "0\t" + dirs[0] + "\tcomplete");
  const HostRun gathered = sweep(file, array, {"--aggregate"});
  ASSERT_EQ(gathered.status, 0) << gathered.err;
  EXPECT_EQ(read_file(array / "aggregate.md"), table);
  EXPECT_EQ(read_file(array / "aggregate.csv"), csv);
}

TEST(Sweep, MpirunWithTwoRanksAggregatesExactlyAsASerialRun) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
#ifndef MTHRL_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  const fs::path file = sweep_file(small_sweep());
  const fs::path serial = testing::scratch_dir("serial") / "sweep";
  ASSERT_EQ(sweep(file, serial, {"--workers", "1"}).status, 0);
  const fs::path ranks = testing::scratch_dir("mpi") / "sweep";
  const HostRun mpi =
      sweep(file, ranks, {}, {MTHRL_MPIEXEC, "-n", "2", "--oversubscribe", "--allow-run-as-root"});
  ASSERT_EQ(mpi.status, 0) << mpi.err;
  EXPECT_EQ(read_file(ranks / "aggregate.md"), read_file(serial / "aggregate.md"));
  EXPECT_EQ(read_file(ranks / "aggregate.csv"), read_file(serial / "aggregate.csv"));
  EXPECT_EQ(run_dirs(ranks), run_dirs(serial));
#endif
}

TEST(Sweep, AKilledSweepFinishesOnARerunWithoutRedoingFinishedRuns) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file =
      sweep_file(fmt::format("configs: [{}]\nseeds: [0, 1, 2]\n"
                             "set: [runner.episodes=100, runner.eval_every=0, env.duration=20]\n"
                             "eval: {{episodes: 2, set: [env.duration=10]}}\n",
                             shipped_config("mthrl_h")));
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const pid_t pid = start_host({"sweep", file.string(), "--out", out.string(), "--workers", "1"},
                               testing::scratch_dir("log") / "log");
  ASSERT_GT(pid, 0);
  // Kill the sweep and its run in the middle of the second run: the first is complete.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  fs::path finished;
  while (std::chrono::steady_clock::now() < deadline) {
    std::vector<fs::path> complete;
    bool partial = false;
    if (fs::exists(out / "runs")) {
      for (const auto& entry : fs::directory_iterator(out / "runs")) {
        if (entry.path().extension() == ".partial") partial = true;
        if (fs::exists(entry.path() / "sweep-run.yaml")) complete.push_back(entry.path());
      }
    }
    if (complete.size() == 1 && partial) {
      finished = complete.front();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(finished.empty()) << "the sweep never had one run complete and one under way";
  ASSERT_EQ(::kill(-pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const auto stamped = fs::last_write_time(finished / "sweep-run.yaml");

  const HostRun rerun = sweep(file, out, {"--workers", "1"});
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_THAT(rerun.err, StartsWith("sweep: 1/3 runs done, 0 running, 0 failed"));
  EXPECT_EQ(fs::last_write_time(finished / "sweep-run.yaml"), stamped);
  const std::vector<std::string> dirs = run_dirs(out);
  ASSERT_EQ(dirs.size(), 3u);  // no .partial left
  for (const std::string& dir : dirs) {
    EXPECT_TRUE(fs::exists(out / "runs" / dir / "sweep-run.yaml")) << dir;
  }
  EXPECT_THAT(read_file(out / "aggregate.md"), HasSubstr("Runs: 3 of 3 complete"));
}

TEST(Sweep, AFailedRunIsReportedWithItsErrorAndDoesNotStopTheOthers) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file = sweep_file(small_sweep());
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const std::string listed = lines(sweep(file, out, {"--list"}).out).at(1);  // "1\t<id>\tpending"
  const std::string id = listed.substr(2, listed.rfind('\t') - 2);
  ASSERT_THAT(id, StartsWith("mthrl_h-s1-"));
  // A directory where the run's log belongs: the run cannot start.
  testing::write_file(out / "logs" / (id + ".log") / "obstacle", "");
  const HostRun run = sweep(file, out, {"--workers", "2"});
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr("sweep: " + id + " failed: "));
  EXPECT_THAT(run.err, HasSubstr("mthrl: error: 1 of 4 runs are missing from the aggregate"));
  EXPECT_THAT(run.err, HasSubstr("sweep: 3/4 runs done, 0 running, 1 failed"));
  const std::string table = read_file(out / "aggregate.md");
  EXPECT_THAT(table, HasSubstr("Runs: 3 of 4 complete: mthrl_h (seed 0: 2 test episodes); ppo "
                               "(seeds 0, 1: 4 test episodes)."));
  EXPECT_THAT(table, HasSubstr("Missing runs:\n- " + id + ": "));

  fs::remove_all(out / "logs" / (id + ".log"));
  const HostRun rerun = sweep(file, out, {"--workers", "2"});
  EXPECT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_THAT(rerun.err, StartsWith("sweep: 3/4 runs done, 0 running, 0 failed"));
  EXPECT_THAT(read_file(out / "aggregate.md"), HasSubstr("Runs: 4 of 4 complete"));
}

TEST(Sweep, AChangedConfigGetsNewRunsAndIsNeverMixedWithTheOld) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const std::string base = "configs: [" + shipped_config("ppo") + "]\nseeds: [0]\n";
  const std::string eval = "eval: {episodes: 1, set: [env.duration=10]}\n";
  ASSERT_EQ(
      sweep(sweep_file(base + "set: [runner.episodes=1, env.duration=10]\n" + eval), out).status,
      0);
  const std::vector<std::string> before = run_dirs(out);
  const HostRun changed =
      sweep(sweep_file(base + "set: [runner.episodes=2, env.duration=10]\n" + eval), out);
  ASSERT_EQ(changed.status, 0) << changed.err;
  const std::vector<std::string> after = run_dirs(out);
  ASSERT_EQ(before.size(), 1u);
  ASSERT_EQ(after.size(), 2u);
  EXPECT_NE(after[0], after[1]);
  EXPECT_THAT(read_file(out / "aggregate.md"), HasSubstr("Runs: 1 of 1 complete"));
}

}  // namespace
}  // namespace mthrl
