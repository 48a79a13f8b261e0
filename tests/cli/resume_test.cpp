// `mthrl train --resume`: a run killed at any point (between checkpoints, halfway through writing
// one, from outside at an arbitrary moment), stopped by SIGTERM, or with its newest checkpoint
// corrupt, ends after resuming with the progress.csv, eval.csv (wall_s aside) and model files of
// an uninterrupted run, byte for byte, model-best/ included. A diverging learner stops the run and
// keeps the last good checkpoint.

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "mthrl/io/csv_columns.hpp"
#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::HostRun;
using testing::lines;
using testing::read;
using testing::run_host;

constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;

// MTHRL-HS (every kind of state: two learners, the Eq. 15 side data, the APF module, the env),
// small enough that both levels train within 12 short episodes. Checkpoints after episodes 3,
// 6, 9 and 12; validations after every second episode, so checkpoints and eval.csv rows
// interleave.
std::vector<std::string> train_args(const fs::path& dir, std::int64_t episodes = 12) {
  std::vector<std::string> args = {"train", testing::shipped_config("mthrl_hs"), "--run-dir",
                                   dir.string()};
  for (const std::string& set :
       {fmt::format("runner.episodes={}", episodes), std::string("runner.eval_every=2"),
        std::string("runner.eval_episodes=1"), std::string("runner.checkpoint_every=3"),
        std::string("env.duration=20"), std::string("low.train.start=32"),
        std::string("low.batch_size=16"), std::string("high.train.start=8"),
        std::string("high.batch_size=8"), std::string("low.actor.hidden=[32]"),
        std::string("low.critic.hidden=[32]"), std::string("high.actor.hidden=[32]"),
        std::string("high.critic.hidden=[32]")}) {
    args.insert(args.end(), {"--set", set});
  }
  return args;
}

// train_args at seed 1, whose validations improve at episodes 4, 6, 8 and 10: model-best/ is
// replaced four times, and is not the final model.
std::vector<std::string> improving_args(const fs::path& dir, std::int64_t checkpoint_every = 3) {
  std::vector<std::string> args = train_args(dir);
  args.insert(args.end(), {"--set", "runner.seed=1", "--set",
                           fmt::format("runner.checkpoint_every={}", checkpoint_every)});
  return args;
}

// `mthrl ARGS...` with MTHRL_TEST_CRASH=<point> (core/src/runner/crash_point.hpp).
HostRun run_crashing_at(const std::string& point, const std::vector<std::string>& args) {
  return run_host(args, {"env", "MTHRL_TEST_CRASH=" + point});
}

HostRun resume(const fs::path& dir, const std::string& crash_point = "") {
  const std::vector<std::string> args = {"train", "--resume", dir.string()};
  return crash_point.empty() ? run_host(args) : run_crashing_at(crash_point, args);
}

// A CSV without its column `column` (wall_s: the only one that may differ between runs).
std::string without_column(const std::string& csv, std::size_t column) {
  std::string out;
  for (const std::string& line : lines(csv)) {
    std::size_t from = 0;
    for (std::size_t c = 0; c < column; ++c) from = line.find(',', from) + 1;
    out += line.substr(0, from) + line.substr(line.find(',', from) + 1) + "\n";
  }
  return out;
}

// What a resumed run must reproduce byte for byte.
struct RunOutput {
  std::string progress, eval, high, low, best_high, best_low, best_validation;
  bool operator==(const RunOutput&) const = default;
};

RunOutput output(const fs::path& dir) {
  return {without_column(read(dir / "progress.csv"), 3),
          without_column(read(dir / "eval.csv"), 2),
          read(dir / "model" / "high.state"),
          read(dir / "model" / "low.state"),
          read(dir / "model-best" / "high.state"),
          read(dir / "model-best" / "low.state"),
          read(dir / "model-best" / "validation.yaml")};
}

// The uninterrupted run, trained once per test process (ctest runs each test in its own).
const RunOutput& reference() {
  static const RunOutput* const once = [] {
    const fs::path dir = testing::scratch_dir("reference") / "run";
    const HostRun run = run_host(train_args(dir));
    EXPECT_EQ(run.status, 0) << run.err;
    return new RunOutput(output(dir));
  }();
  return *once;
}

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  }
};

TEST_F(Resume, TheReferenceRunTrainsBothLevelsAndInterleavesCheckpointsAndValidations) {
  ASSERT_EQ(lines(reference().progress).size(), 13u);
  ASSERT_EQ(lines(reference().eval).size(), 7u);
  // Both levels have trained: their update columns are there.
  EXPECT_THAT(lines(reference().progress)[0], HasSubstr("low.critic_loss"));
  EXPECT_THAT(lines(reference().progress)[0], HasSubstr("high.critic_loss"));
}

TEST_F(Resume, ModelBestHoldsTheModelOfTheValidationWithTheHighestTR) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  ASSERT_EQ(run_host(improving_args(dir, 1)).status, 0);  // model/ after every episode
  // The first of the highest mean TRs in eval.csv (written shortest round-trip, so the same text
  // formats back from the number).
  const io::CsvColumns validations = io::read_csv_columns(dir / "eval.csv", {"episode", "TR"});
  const std::vector<double>& tr = validations.at("TR");
  const auto first_highest = std::max_element(tr.begin(), tr.end()) - tr.begin();
  const auto best = static_cast<std::int64_t>(validations.at("episode")[first_highest]);
  const double best_tr = tr[first_highest];
  ASSERT_GT(best, 2);   // replaced at least once
  ASSERT_LT(best, 12);  // not the final model: the test tells the two apart
  EXPECT_EQ(read(dir / "model-best" / "validation.yaml"),
            fmt::format("episode: {}\nTR: {}\n", best, best_tr));
  // The same run killed before its first step past the best validation: model/ is then the
  // model that validation ran.
  const fs::path cut = testing::scratch_dir("cut") / "run";
  EXPECT_EQ(run_crashing_at(fmt::format("episode:{}", best + 1), improving_args(cut, 1)).status,
            128 + SIGKILL);
  EXPECT_EQ(read(cut / "model" / "high.state"), read(dir / "model-best" / "high.state"));
  EXPECT_EQ(read(cut / "model" / "low.state"), read(dir / "model-best" / "low.state"));
  EXPECT_NE(read(dir / "model" / "low.state"), read(dir / "model-best" / "low.state"));
}

TEST_F(Resume, AKillInTheSwapOfModelBestLosesNothing) {
  const fs::path whole = testing::scratch_dir("whole") / "run";
  ASSERT_EQ(run_host(improving_args(whole)).status, 0);
  const fs::path dir = testing::scratch_dir("run") / "run";
  // Killed in the third replacement, after the checkpoint of episode 6.
  EXPECT_EQ(run_crashing_at("best-model:8", improving_args(dir)).status, 128 + SIGKILL);
  EXPECT_FALSE(fs::exists(dir / "model-best"));  // the old one gone, the new one beside it
  EXPECT_TRUE(fs::exists(dir / "model-best.new" / "validation.yaml"));
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_FALSE(fs::exists(dir / "model-best.new"));
  EXPECT_EQ(output(dir), output(whole));
}

TEST_F(Resume, AfterKillsBetweenCheckpointsTheRunIsBitIdentical) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  EXPECT_EQ(run_crashing_at("episode:5", train_args(dir)).status, 128 + SIGKILL);
  // Killed again after its own checkpoint (9) and one more episode's row.
  EXPECT_EQ(resume(dir, "episode:10").status, 128 + SIGKILL);
  EXPECT_EQ(lines(read(dir / "progress.csv")).size(), 11u);  // rows 10: beyond the checkpoint
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("resuming"));
  EXPECT_EQ(output(dir), reference());
}

TEST_F(Resume, AKillDuringACheckpointWriteLosesOnlyThatCheckpoint) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  EXPECT_EQ(run_crashing_at("checkpoint:6", train_args(dir)).status, 128 + SIGKILL);
  EXPECT_FALSE(fs::exists(dir / "checkpoints" / "ckpt-6.state"));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "ckpt-3.state"));
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_THAT(resumed.err, ::testing::Not(HasSubstr("unusable")));
  EXPECT_EQ(output(dir), reference());
}

TEST_F(Resume, ACorruptCheckpointIsReportedAndThePreviousOneUsed) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  EXPECT_EQ(run_crashing_at("episode:10", train_args(dir)).status, 128 + SIGKILL);
  const fs::path newest = dir / "checkpoints" / "ckpt-9.state";
  std::string bytes = read(newest);
  ASSERT_GT(bytes.size(), 1000u);
  bytes[bytes.size() / 2] ^= 0x10;  // one flipped bit in the middle
  testing::write_file(newest, bytes);
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("ckpt-9.state: unusable checkpoint: checksum mismatch"));
  EXPECT_THAT(resumed.err, HasSubstr("falling back to ckpt-6.state"));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "ckpt-9.state.unusable"));
  EXPECT_EQ(output(dir), reference());
}

TEST_F(Resume, NoUsableCheckpointIsAnError) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  EXPECT_EQ(run_crashing_at("episode:4", train_args(dir)).status, 128 + SIGKILL);
  const fs::path only = dir / "checkpoints" / "ckpt-3.state";
  testing::write_file(only, read(only).substr(0, 100));  // truncated
  const HostRun resumed = resume(dir);
  EXPECT_EQ(resumed.status, 1);
  EXPECT_THAT(resumed.err, HasSubstr("ckpt-3.state: unusable checkpoint: truncated"));
  EXPECT_EQ(lines(resumed.err).size(), 2u) << resumed.err;  // "resuming ..." and the error
}

TEST_F(Resume, SigtermAfterAnEpisodeCutsItsValidationShortAndTheResumeRunsIt) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  // The process sends itself SIGTERM after episode 4's row, before the validation due after it:
  // the handler's path, deterministically. The validation is not logged, and runs on resume.
  const HostRun stopped = run_crashing_at("sigterm:4", train_args(dir));
  EXPECT_EQ(stopped.status, 128 + SIGTERM) << stopped.err;
  EXPECT_THAT(stopped.err, HasSubstr("stopped by SIGTERM after episode 4; checkpoint written"));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "ckpt-4.state"));
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(output(dir), reference());
}

// SIGTERM in the middle of an episode (of the reference's 131 steps, 119 do not end an episode: the
// 13th of those is in episode 1, before either level trains; the 52nd in episode 5, both training;
// the 110th in episode 11): the step ends, the
// checkpoint holds the episode's progress, and the resume goes on from the next step.
TEST_F(Resume, SigtermInTheMiddleOfAnEpisodeStopsAfterTheStepAndTheResumeIsBitIdentical) {
  for (const int step : {13, 52, 110}) {
    const fs::path dir = testing::scratch_dir("run") / fmt::format("run{}", step);
    const HostRun stopped = run_crashing_at(fmt::format("sigterm-step:{}", step), train_args(dir));
    EXPECT_EQ(stopped.status, 128 + SIGTERM) << stopped.err;
    EXPECT_THAT(stopped.err, HasSubstr("stopped by SIGTERM in training episode"));
    EXPECT_THAT(stopped.err, HasSubstr("(its steps so far are in the checkpoint)"));
    const HostRun resumed = resume(dir);
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    // From the checkpoint in the middle of the episode, not from an older one.
    EXPECT_THAT(resumed.err, HasSubstr("resumed in the middle of training episode"));
    EXPECT_THAT(resumed.err, ::testing::Not(HasSubstr("unusable")));
    EXPECT_EQ(output(dir), reference()) << "stopped at step " << step;
  }
}

// The same on highD-format replay: the highd env's state (its episode's traffic, the reactive
// vehicles' simulated part) carries a run through a stop in the middle of an episode (the
// untrained PPO's 4 episodes last 46 steps; the 25th that does not end one is in episode 3).
TEST_F(Resume, ARunOnHighdReplayResumesBitIdenticallyFromTheMiddleOfAnEpisode) {
  const fs::path data = testing::scratch_dir("highd") / "recording";
  ASSERT_EQ(run_host({"export-highd", "--out", data.string(), "--duration", "60"}).status, 0);
  const auto args = [&](const fs::path& dir) {
    std::vector<std::string> a = {"train", testing::shipped_config("ppo"), "--run-dir",
                                  dir.string()};
    for (const std::string& set :
         {std::string("env={plugin: highd}"), "env.path=" + data.string(),
          std::string("env.reactive=true"), std::string("runner.episodes=4"),
          std::string("runner.eval_every=2"), std::string("runner.eval_episodes=1"),
          std::string("runner.checkpoint_every=1"), std::string("low.rollout=64"),
          std::string("low.epochs=2"), std::string("low.minibatches=2"),
          std::string("low.actor.hidden=[32]"), std::string("low.critic.hidden=[32]")}) {
      a.insert(a.end(), {"--set", set});
    }
    return a;
  };
  const fs::path whole = testing::scratch_dir("whole") / "run";
  const HostRun uninterrupted = run_host(args(whole));
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.err;
  const fs::path dir = testing::scratch_dir("run") / "run";
  const HostRun stopped = run_crashing_at("sigterm-step:25", args(dir));
  ASSERT_EQ(stopped.status, 128 + SIGTERM) << stopped.err;
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("resumed in the middle of training episode"));
  EXPECT_EQ(without_column(read(dir / "progress.csv"), 3),
            without_column(read(whole / "progress.csv"), 3));
  EXPECT_EQ(without_column(read(dir / "eval.csv"), 2), without_column(read(whole / "eval.csv"), 2));
  EXPECT_EQ(read(dir / "model" / "low.state"), read(whole / "model" / "low.state"));
}

TEST_F(Resume, AKillFromOutsideAtAnArbitraryMomentCostsOnlyTheEpisodesSinceTheCheckpoint) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  const fs::path log = testing::scratch_dir("log") / "train.log";
  const pid_t pid = testing::start_host(train_args(dir), log);
  ASSERT_GT(pid, 0);
  // SIGKILL once the first checkpoint is on disk (or when the run has ended anyway).
  int status = 0;
  while (!fs::exists(dir / "checkpoints" / "ckpt-3.state") &&
         ::waitpid(pid, &status, WNOHANG) == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(output(dir), reference());
}

TEST_F(Resume, ARunThatAnotherProcessTrainsIsRefused) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  ASSERT_EQ(run_crashing_at("sigterm:4", train_args(dir)).status, 128 + SIGTERM);
  {
    // This test process holds the run's lock, as a second `mthrl train` would.
    const int fd = ::open((dir / "train.lock").c_str(), O_RDWR);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    ASSERT_EQ(::ftruncate(fd, 0), 0);
    ASSERT_EQ(::write(fd, "4242", 4), 4);
    const HostRun refused = resume(dir);
    ::close(fd);
    EXPECT_EQ(refused.status, 2);
    EXPECT_EQ(refused.err, "mthrl: " + dir.string() +
                               ": another mthrl train (pid 4242) is training this run; wait for "
                               "it or stop it first\n");
  }
  const HostRun resumed = resume(dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(output(dir), reference());
}

TEST_F(Resume, RefusesADirectoryThatIsNotARunAndAResumeWithAConfig) {
  const fs::path empty = testing::scratch_dir("not-a-run");
  const HostRun not_a_run = resume(empty);
  EXPECT_EQ(not_a_run.status, 2);
  EXPECT_THAT(not_a_run.err, HasSubstr("not a run directory of `mthrl train` (no run.yaml)"));
  EXPECT_EQ(lines(not_a_run.err).size(), 1u) << not_a_run.err;
  const HostRun with_config =
      run_host({"train", testing::shipped_config("mthrl_hs"), "--resume", empty.string()});
  EXPECT_EQ(with_config.status, 2);
  EXPECT_THAT(with_config.err, HasSubstr("takes no CONFIG, --set or --run-dir"));
}

TEST_F(Resume, ADivergingLearnerStopsTheRunAndKeepsTheLastGoodCheckpoint) {
  const fs::path dir = testing::scratch_dir("run") / "run";
  std::vector<std::string> args = train_args(dir);
  args.insert(args.end(), {"--set", "low.critic.lr=1e30", "--set", "low.critic.lr_final=1e30"});
  const HostRun run = run_host(args);
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr("the low level diverged: low.critic_loss = inf in training "
                                 "episode 4"));
  const fs::path good = dir / "checkpoints" / "ckpt-3.state";
  ASSERT_TRUE(fs::exists(good));
  EXPECT_EQ(lines(read(dir / "progress.csv")).size(), 4u);  // header and 3 episodes
  // The checkpoint before the divergence still loads: a resume diverges at the same place.
  const HostRun resumed = resume(dir);
  EXPECT_EQ(resumed.status, 1);
  EXPECT_THAT(resumed.err, HasSubstr("the low level diverged"));
}

}  // namespace
}  // namespace mthrl
