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

// MTHRL-H over `seeds`, trained for `episodes` episodes of at most 20 s, tested on
// `test_episodes` of at most 10 s.
fs::path mthrl_h_sweep(const std::string& seeds, int episodes, int test_episodes) {
  return sweep_file(
      fmt::format("configs: [{}]\nseeds: {}\n"
                  "set: [runner.episodes={}, runner.eval_every=0, env.duration=20]\n"
                  "eval: {{episodes: {}, set: [env.duration=10]}}\n",
                  shipped_config("mthrl_h"), seeds, episodes, test_episodes));
}

// A short highD-format recording for an env test (`mthrl export-highd`); empty if it failed.
fs::path exported_recording() {
  const fs::path data = testing::scratch_dir("highd") / "recording";
  const HostRun exported = run_host({"export-highd", "--out", data.string(), "--duration", "30"});
  EXPECT_EQ(exported.status, 0) << exported.err;
  return exported.status == 0 ? data : fs::path();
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

TEST(Sweep, ItsScalarsAreReadByTheConfigRulesAndRefusedAtTheirPlace) {
  const std::string head = "configs: [" + shipped_config("ppo") + "]\n";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"seeds: [0, -1]\n", ":2:12: seeds: must be >= 0, got -1"},
      {"seeds: [0x1]\n", ":2:9: seeds: expected an integer, got '0x1'"},
      {"seeds: [0]\neval: {episodes: 0}\n", ":3:18: eval.episodes: must be >= 1, got 0"},
      {"seeds: [0]\neval: {record: 1.5}\n", ":3:16: eval.record: expected an integer, got '1.5'"},
      {"seeds: [0]\neval: {best: yes}\n", ":3:14: eval.best: expected true or false, got 'yes'"},
      // Quoted, "true" is a string, as in a config.
      {"seeds: [0]\neval: {best: 'true'}\n",
       ":3:14: eval.best: expected true or false, got 'true'"},
      {"seeds: [0]\norder: [seeds_first]\n", ":3:8: order: expected a string, got a list"}};
  const fs::path out = testing::scratch_dir("out") / "sweep";
  for (const auto& [text, error] : refused) {
    const fs::path file = sweep_file(head + text);
    const HostRun run = sweep(file, out, {"--list"});
    EXPECT_EQ(run.status, 2) << text;
    EXPECT_EQ(run.err, "mthrl: config error: " + file.string() + error + "\n") << text;
  }
  // Any letter case, as a config's booleans.
  const HostRun capital =
      sweep(sweep_file(head + "seeds: [0]\neval: {best: True}\n"), out, {"--list"});
  EXPECT_EQ(capital.status, 0) << capital.err;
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
  // No run validated (runner.eval_every=0): no validation table.
  EXPECT_FALSE(fs::exists(serial / "validation.csv"));
  EXPECT_THAT(table, ::testing::Not(HasSubstr("Validation during training")));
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
  const fs::path file = mthrl_h_sweep("[0, 1, 2]", 100, 2);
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

// Sends SIGTERM to the sweep `pid` alone once a run under `out` is training, and waits for the
// sweep to exit: the run's directory, and the sweep's exit status (-1 unless it exited).
struct Stopped {
  fs::path run;
  int status = -1;
};
Stopped sigterm_while_training(pid_t pid, const fs::path& out) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  Stopped stopped;
  while (stopped.run.empty() && std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(out / "runs")) {
      for (const auto& entry : fs::directory_iterator(out / "runs")) {
        if (lines(read_file(entry.path() / "progress.csv")).size() > 2) stopped.run = entry.path();
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (stopped.run.empty() || ::kill(pid, SIGTERM) != 0) ::kill(pid, SIGKILL);
  int status = 0;
  if (::waitpid(pid, &status, 0) == pid && WIFEXITED(status)) stopped.status = WEXITSTATUS(status);
  return stopped;
}

// The run's log says that the signal stopped its training with a checkpoint: between two steps,
// or between an episode and the next, wherever the signal found it.
void expect_stopped_with_a_checkpoint(const fs::path& out, const fs::path& run) {
  EXPECT_EQ(run.extension(), ".partial");
  EXPECT_THAT(read_file(out / "logs" / (run.stem().string() + ".log")),
              ::testing::ContainsRegex("stopped by SIGTERM (after episode|in training episode) "
                                       "[0-9]+.*; checkpoint written"));
}

TEST(Sweep, SigtermStopsTheSweepAndItsRunWithACheckpointAndARerunResumesIt) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file = mthrl_h_sweep("[0, 1]", 200, 1);
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const fs::path log = testing::scratch_dir("log") / "log";
  const pid_t pid =
      start_host({"sweep", file.string(), "--out", out.string(), "--workers", "1"}, log);
  ASSERT_GT(pid, 0);
  const Stopped stopped = sigterm_while_training(pid, out);
  ASSERT_FALSE(stopped.run.empty()) << "the first run never trained";
  EXPECT_EQ(stopped.status, 143);
  EXPECT_THAT(read_file(log), HasSubstr("mthrl: sweep stopped by SIGTERM: 0 of 2 runs complete"));
  expect_stopped_with_a_checkpoint(out, stopped.run);
  EXPECT_EQ(run_dirs(out).size(), 1u);  // the second run never started

  const HostRun rerun = sweep(file, out, {"--workers", "1"});
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_THAT(read_file(out / "logs" / (stopped.run.stem().string() + ".log")),
              HasSubstr("resuming"));
  EXPECT_THAT(read_file(out / "aggregate.md"), HasSubstr("Runs: 2 of 2 complete"));
}

// The Slurm-array form: `--index I` passes the signal on to its run as a whole sweep does.
TEST(Sweep, SigtermStopsAnIndexRunWithACheckpointAndTheSameIndexResumesIt) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file = mthrl_h_sweep("[0, 1]", 200, 1);
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const fs::path log = testing::scratch_dir("log") / "log";
  const pid_t pid =
      start_host({"sweep", file.string(), "--out", out.string(), "--index", "1"}, log);
  ASSERT_GT(pid, 0);
  const Stopped stopped = sigterm_while_training(pid, out);
  ASSERT_FALSE(stopped.run.empty()) << "the run never trained";
  EXPECT_EQ(stopped.status, 143);
  EXPECT_THAT(stopped.run.filename().string(), StartsWith("mthrl_h-s1-"));
  EXPECT_THAT(read_file(log), HasSubstr(stopped.run.stem().string() +
                                        " stopped; its checkpoint resumes it in the next sweep"));
  expect_stopped_with_a_checkpoint(out, stopped.run);

  const HostRun rerun = sweep(file, out, {"--index", "1"});
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_THAT(read_file(out / "logs" / (stopped.run.stem().string() + ".log")),
              HasSubstr("resuming"));
  const std::vector<std::string> listed = lines(sweep(file, out, {"--list"}).out);
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_THAT(listed[0], ::testing::EndsWith("\tpending"));  // the other index never ran
  EXPECT_THAT(listed[1], ::testing::EndsWith("\tcomplete"));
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

// The run ids that `--list` prints, in the sweep's order, without their hash.
std::vector<std::string> listed_runs(const fs::path& file) {
  std::vector<std::string> runs;
  for (const std::string& line :
       lines(sweep(file, testing::scratch_dir("list") / "s", {"--list"}).out)) {
    const std::string id = line.substr(line.find('\t') + 1);
    runs.push_back(id.substr(0, id.rfind('-')));
  }
  return runs;
}

TEST(Sweep, SeedsFirstRunsEveryMethodAtASeedBeforeTheNextSeed) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  EXPECT_EQ(listed_runs(sweep_file(small_sweep())),
            (std::vector<std::string>{"mthrl_h-s0", "mthrl_h-s1", "ppo-s0", "ppo-s1"}));
  EXPECT_EQ(listed_runs(sweep_file(small_sweep() + "order: seeds_first\n")),
            (std::vector<std::string>{"mthrl_h-s0", "ppo-s0", "mthrl_h-s1", "ppo-s1"}));
  const fs::path file = sweep_file(small_sweep() + "order: seed_first\n");
  const HostRun refused = sweep(file, testing::scratch_dir("out") / "sweep");
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr(":5:8: order: expected methods_first or seeds_first, got "
                                     "'seed_first'; did you mean 'seeds_first'?"));
}

TEST(Sweep, TheValidationOfTheRunsIsTabledForTuning) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file = sweep_file(
      fmt::format("configs: [{}]\nseeds: [0, 1]\n"
                  "set: [runner.episodes=4, runner.eval_every=1, runner.eval_episodes=1, "
                  "env.duration=5]\neval: {{episodes: 1, set: [env.duration=5]}}\n",
                  shipped_config("ppo")));
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const HostRun run = sweep(file, out);
  ASSERT_EQ(run.status, 0) << run.err;
  // Each run's late TR: the mean of its last 3 of 4 validations; its best: the highest of the 4;
  // the row: the means over the runs.
  double late = 0, best = 0;
  for (const std::string& dir : run_dirs(out)) {
    const std::vector<std::string> rows = lines(read_file(out / "runs" / dir / "eval.csv"));
    ASSERT_EQ(rows.size(), 5u) << dir;
    double highest = -1e300;
    for (std::size_t r = 1; r < 5; ++r) {
      const std::string& row = rows[r];
      std::size_t at = 0;
      for (int c = 0; c < 3; ++c) at = row.find(',', at) + 1;  // episode,episodes,wall_s,TR
      const double tr = std::stod(row.substr(at));
      if (r >= 2) late += tr / 6;
      highest = std::max(highest, tr);
    }
    best += highest / 2;
  }
  const std::vector<std::string> table = lines(read_file(out / "validation.csv"));
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0], "method,runs,TR_late,CR_episode_late,TR_last,last_episode,TR_best");
  EXPECT_THAT(table[1], StartsWith("ppo,2,"));
  EXPECT_NEAR(std::stod(table[1].substr(6)), late, 1e-9);
  EXPECT_NEAR(std::stod(table[1].substr(table[1].rfind(',') + 1)), best, 1e-9);
  EXPECT_THAT(table[1], HasSubstr(",4,"));  // the last validation's episode
  const std::string aggregate = read_file(out / "aggregate.md");
  EXPECT_THAT(aggregate, HasSubstr("| Method | runs | TR, last 3 |"));
  // The driving checks pool the test steps of both runs: one test episode of at most 50 steps each.
  EXPECT_THAT(aggregate,
              HasSubstr("| Method | test steps | below 5 m/s | abs(heading) p99 [deg] |"));
  EXPECT_THAT(aggregate, ::testing::ContainsRegex(
                             "\\| ppo \\| [0-9]+ \\| [0-9.]+% \\| [0-9]+ \\| [0-9]+ \\|"));
}

TEST(Sweep, TracesAndAnEnvTestAddedLaterAreMadeFromTheCompleteRunsWithoutTraining) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path data = exported_recording();
  ASSERT_FALSE(data.empty());
  const std::string base = fmt::format(
      "configs: [{}]\nseeds: [0, 1]\nset: [runner.episodes=2, runner.eval_every=0, "
      "env.duration=5]\n",
      shipped_config("ppo"));
  const fs::path out = testing::scratch_dir("out") / "sweep";
  const HostRun first =
      sweep(sweep_file(base + "eval: {episodes: 2, set: [env.duration=5]}\n"), out);
  ASSERT_EQ(first.status, 0) << first.err;
  const std::vector<std::string> dirs = run_dirs(out);
  ASSERT_EQ(dirs.size(), 2u);
  const fs::path test = out / "runs" / dirs[0] / "test";
  EXPECT_FALSE(fs::exists(test / "traces"));
  const auto stamped = fs::last_write_time(out / "runs" / dirs[0] / "sweep-run.yaml");
  const std::string episodes = read_file(test / "episodes.csv");

  const HostRun second = sweep(
      sweep_file(base + fmt::format("eval:\n  episodes: 2\n  record: 1\n  set: [env.duration=5]\n"
                                    "  envs:\n    highd: {{episodes: 3, set: [env.path={}]}}\n",
                                    data.string())),
      out);
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_EQ(run_dirs(out), dirs);  // the same runs: record and envs are not in their identity
  EXPECT_EQ(fs::last_write_time(out / "runs" / dirs[0] / "sweep-run.yaml"), stamped);
  // The traces of `record`, from the same test again: its results come out the same.
  EXPECT_TRUE(fs::exists(test / "traces" / "episode_0.json"));
  EXPECT_FALSE(fs::exists(test / "traces" / "episode_1.json"));
  EXPECT_EQ(read_file(test / "episodes.csv"), episodes);
  for (const std::string& dir : dirs) {
    EXPECT_EQ(lines(read_file(out / "runs" / dir / "test-highd" / "episodes.csv")).size(), 4u);
  }
  const std::string table = read_file(out / "aggregate-highd.md");
  EXPECT_THAT(table, HasSubstr("On the highd env (`mthrl eval RUN --env highd`, no retraining)"));
  EXPECT_THAT(table, HasSubstr("ppo (seeds 0, 1: 6 test episodes)"));
  EXPECT_THAT(read_file(out / "aggregate-highd.csv"), StartsWith("stat,method,TR,"));

  // A recording that is not there is refused before anything runs: the env plugin's one line.
  const HostRun refused =
      sweep(sweep_file(base + "eval:\n  envs:\n    highd: {set: [env.path=/nonexistent]}\n"), out);
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("env plugin 'highd' failed to create: highd: /nonexistent is "
                                     "not a directory"));
  EXPECT_EQ(lines(refused.err).size(), 1u) << refused.err;
}

TEST(Sweep, TheBestValidatedModelsAreTestedAndTabledBesideTheFinalOnes) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path data = exported_recording();
  ASSERT_FALSE(data.empty());
  // PPO at two seeds, and the rule reference, which learns nothing: its one model is its best.
  const std::string base = fmt::format(
      "configs: [{}]\nseeds: [0, 1]\nset: [runner.episodes=4, runner.eval_every=1, "
      "runner.eval_episodes=1, env.duration=5]\n"
      "runs:\n  - {{config: {}, seed: 0, set: [runner.episodes=0], name: idm_stanley}}\n",
      shipped_config("ppo"), shipped_config("idm_stanley"));
  const std::string eval = "eval:\n  episodes: 2\n  set: [env.duration=5]\n";
  const fs::path out = testing::scratch_dir("out") / "sweep";
  ASSERT_EQ(sweep(sweep_file(base + eval), out).status, 0);
  const std::vector<std::string> dirs = run_dirs(out);
  ASSERT_EQ(dirs.size(), 3u);
  ASSERT_THAT(dirs[0], StartsWith("idm_stanley-"));
  EXPECT_FALSE(fs::exists(out / "runs" / dirs[1] / "test-best"));

  // Added later: made from the complete runs' model-best/, which they have.
  const HostRun best = sweep(
      sweep_file(
          base + eval +
          fmt::format("  best: true\n  envs:\n    highd: {{episodes: 3, set: [env.path={}]}}\n",
                      data.string())),
      out);
  ASSERT_EQ(best.status, 0) << best.err;
  EXPECT_EQ(run_dirs(out), dirs);  // best is not in a run's identity
  EXPECT_FALSE(fs::exists(out / "runs" / dirs[0] / "test-best"));
  const fs::path run = out / "runs" / dirs[1];
  EXPECT_EQ(lines(read_file(run / "test-best" / "episodes.csv")).size(), 3u);
  EXPECT_EQ(lines(read_file(run / "test-best-highd" / "episodes.csv")).size(), 4u);
  // The same test as `mthrl eval --model best` by hand.
  const fs::path by_hand = testing::scratch_dir("by-hand") / "test";
  ASSERT_EQ(run_host({"eval", run.string(), "--model", "best", "--episodes", "2", "--out",
                      by_hand.string(), "--set", "env.duration=5"})
                .status,
            0);
  EXPECT_EQ(read_file(run / "test-best" / "episodes.csv"), read_file(by_hand / "episodes.csv"));
  EXPECT_THAT(read_file(out / "aggregate-best.md"),
              HasSubstr("Table II, the best-validated models (`mthrl eval RUN --model best`)"));
  EXPECT_THAT(read_file(out / "aggregate-best.md"), HasSubstr("ppo (seeds 0, 1: 4 test episodes)"));
  EXPECT_THAT(read_file(out / "aggregate-best.md"),
              HasSubstr("idm_stanley (seed 0: 2 test episodes)"));
  EXPECT_THAT(read_file(out / "aggregate-best.md"), HasSubstr("Runs: 3 of 3 complete"));
  EXPECT_THAT(read_file(out / "aggregate-best-highd.md"),
              HasSubstr("On the highd env, the best-validated models (`mthrl eval RUN --model best "
                        "--env highd`, no retraining)"));
  EXPECT_TRUE(fs::exists(out / "aggregate-best.csv"));
  EXPECT_TRUE(fs::exists(out / "aggregate-highd.md"));

  // Runs that validate nothing have no best model: refused at the key before anything runs.
  const HostRun refused =
      sweep(sweep_file(fmt::format("configs: [{}]\nseeds: [0]\nset: [runner.eval_every=0]\n"
                                   "eval: {{episodes: 2, best: true}}\n",
                                   shipped_config("ppo"))),
            testing::scratch_dir("out") / "other");
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr(":4:21: eval.best: the run ppo-s0 validates nothing"));
  EXPECT_EQ(lines(refused.err).size(), 1u) << refused.err;
}

TEST(Sweep, RetrainingARunWithoutModelBestReproducesItsTestAndAddsTheBestModel) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const fs::path file = sweep_file(fmt::format(
      "configs: [{}]\nseeds: [0, 1]\nset: [runner.episodes=3, runner.eval_every=1, "
      "runner.eval_episodes=1, env.duration=5]\n"
      "runs:\n  - {{config: {}, seed: 0, set: [runner.episodes=0], name: idm_stanley}}\n"
      "eval: {{episodes: 2, set: [env.duration=5], best: true}}\n",
      shipped_config("ppo"), shipped_config("idm_stanley")));
  const fs::path out = testing::scratch_dir("out") / "sweep";
  ASSERT_EQ(sweep(file, out).status, 0);
  const std::vector<std::string> dirs = run_dirs(out);
  ASSERT_EQ(dirs.size(), 3u);
  // The seed-0 run as one trained before model-best existed.
  const fs::path old = out / "runs" / dirs[1], other = out / "runs" / dirs[2];
  fs::remove_all(old / "model-best");
  fs::remove_all(old / "test-best");
  const std::string test = read_file(old / "test" / "episodes.csv");
  const auto other_stamped = fs::last_write_time(other / "sweep-run.yaml");
  const auto rule_stamped = fs::last_write_time(out / "runs" / dirs[0] / "sweep-run.yaml");
  // A plain rerun cannot make its best test: no model-best to run it from.
  EXPECT_EQ(sweep(file, out).status, 0);  // Table II itself is whole
  EXPECT_THAT(read_file(out / "aggregate-best.md"), HasSubstr("- " + dirs[1] + ": no test-best/"));

  const HostRun retrained = sweep(file, out, {"--retrain-missing-best"});
  ASSERT_EQ(retrained.status, 0) << retrained.err;
  EXPECT_TRUE(fs::exists(old / "model-best" / "validation.yaml"));
  EXPECT_EQ(read_file(old / "test" / "episodes.csv"), test);
  EXPECT_TRUE(fs::exists(old / "test-best" / "episodes.csv"));
  EXPECT_EQ(fs::last_write_time(other / "sweep-run.yaml"), other_stamped);  // had one
  EXPECT_EQ(fs::last_write_time(out / "runs" / dirs[0] / "sweep-run.yaml"), rule_stamped);
  EXPECT_THAT(read_file(out / "aggregate-best.md"), HasSubstr("Runs: 3 of 3 complete"));
  // A run with the best model's test but not its weights (a clone of committed results) is not.
  fs::remove_all(other / "model-best");
  ASSERT_EQ(sweep(file, out, {"--retrain-missing-best"}).status, 0);
  EXPECT_EQ(fs::last_write_time(other / "sweep-run.yaml"), other_stamped);
  // The flag needs the sweep to test best models.
  const fs::path plain = testing::write_file(
      testing::scratch_dir("plain") / "sweep.yaml",
      fmt::format("configs: [{}]\nseeds: [0]\neval: {{episodes: 2}}\n", shipped_config("ppo")));
  const HostRun without_best =
      sweep(plain, testing::scratch_dir("plain-out") / "sweep", {"--retrain-missing-best"});
  EXPECT_EQ(without_best.status, 2);
  EXPECT_THAT(without_best.err, HasSubstr("tests no best-validated models (eval.best)"));

  // A run whose retraining does not reproduce its test is reported, and both are kept.
  fs::remove_all(old / "model-best");
  fs::remove_all(old / "test-best");
  testing::write_file(old / "test" / "episodes.csv", test + "0\n");
  const HostRun differs = sweep(file, out, {"--retrain-missing-best"});
  EXPECT_EQ(differs.status, 1);
  EXPECT_THAT(differs.err, HasSubstr("differs from the complete run's"));
  EXPECT_EQ(read_file(old / "test" / "episodes.csv"), test + "0\n");
  EXPECT_TRUE(fs::exists(out / "runs" / (dirs[1] + ".partial") / "test" / "episodes.csv"));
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
