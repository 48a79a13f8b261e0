// episodes.csv and steps.csv: the exact text of known rows, and the files written.

#include <gtest/gtest.h>

#include <vector>

#include "mthrl/metrics/episode_log.hpp"
#include "mthrl/metrics/step_log.hpp"
#include "support/test_paths.hpp"

namespace mthrl::metrics {
namespace {

const EpisodeSummary kEpisode = {.tr = 84.5,
                                 .ds = 12.25,
                                 .tlc = 3,
                                 .as = 0.0125,
                                 .aa = 0.3,
                                 .cdd = 0.1,
                                 .cr_step = 0.001,
                                 .cr_episode = 1,
                                 .ttc_c = 9,
                                 .ttc_t = 9.5,
                                 .tr_train = 80,
                                 .steps = 1000,
                                 .time_s = 100,
                                 .k_low = 0.25,
                                 .high_corrected = 0.5,
                                 .low_corrected = 0.125,
                                 .safety_stops = 2};

TEST(EpisodeLogTest, ColumnsAreTheCsvNamesInOrder) {
  EXPECT_EQ(csv_columns(),
            "TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_C,TTC_T,TR_train,steps,time_s,K_l,"
            "high_corrected,low_corrected,safety_stops");
  EXPECT_EQ(csv_values(kEpisode),
            "84.5,12.25,3,0.0125,0.3,0.1,0.001,1,9,9.5,80,1000,100,0.25,0.5,0.125,2");
}

TEST(EpisodeLogTest, OneRowPerEpisodeWithItsEpisodeAndSeed) {
  EpisodeLog log;
  log.add(0, 1000, kEpisode);
  log.add(1, 18446744073709551615u, {.tr = -1.0 / 3, .steps = 1, .time_s = 0.1});
  EXPECT_EQ(log.csv(),
            "episode,seed,TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_C,TTC_T,TR_train,steps,"
            "time_s,K_l,high_corrected,low_corrected,safety_stops,TR_100s,TLC_100s,"
            "collisions_100s\n"
            "0,1000,84.5,12.25,3,0.0125,0.3,0.1,0.001,1,9,9.5,80,1000,100,0.25,0.5,0.125,2,84.5,3,"
            "1\n"
            "1,18446744073709551615,-0.3333333333333333,0,0,0,0,0,0,0,0,0,0,1,0.1,0,0,0,0,"
            "-333.33333333333326,0,0\n");
  ASSERT_EQ(log.summaries().size(), 2u);
  EXPECT_DOUBLE_EQ(log.summaries()[0].ds, 12.25);
  EXPECT_EQ(log.rows()[1].seed, 18446744073709551615u);

  const std::filesystem::path path = testing::scratch_dir() / "episodes.csv";
  log.write_csv(path);
  EXPECT_EQ(testing::read_file(path), log.csv());
}

TEST(EpisodeLogTest, WritingIntoAMissingDirectoryNamesThePath) {
  const std::filesystem::path path = testing::scratch_dir() / "missing" / "episodes.csv";
  try {
    EpisodeLog().write_csv(path);
    FAIL() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(EpisodeLogTest, ReadsBackWhatItWroteExactly) {
  EpisodeLog log;
  log.add(0, 1000, kEpisode);
  log.add(1, 18446744073709551615u,
          {.tr = -1.0 / 3, .cdd = 1e-300, .steps = 1, .time_s = 0.1, .safety_stops = 2});
  const std::filesystem::path path = testing::scratch_dir() / "episodes.csv";
  log.write_csv(path);
  const EpisodeLog back = EpisodeLog::read_csv(path);
  EXPECT_EQ(back.csv(), log.csv());
  ASSERT_EQ(back.rows().size(), 2u);
  EXPECT_EQ(back.rows()[1].seed, 18446744073709551615u);
  EXPECT_EQ(back.rows()[1].summary.tr, -1.0 / 3);
  EXPECT_EQ(back.rows()[1].summary.steps, 1);
}

TEST(EpisodeLogTest, ReadingAMalformedLogNamesTheLine) {
  const std::string header =
      "episode,seed," + csv_columns() + ",TR_100s,TLC_100s,collisions_100s\n";
  const auto error = [](const std::string& text) {
    try {
      EpisodeLog::parse_csv(text, "e.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(""), "e.csv: empty, not an episodes.csv");
  EXPECT_EQ(error("episode,seed,TR\n"), "e.csv:1: not the header of episodes.csv");
  EXPECT_EQ(error(header + "0,1,2\n"), "e.csv:2: 3 fields, expected 22");
  EXPECT_EQ(error(header + "0,1,x,0,0,0,0,0,0,0,0,0,0,1,0.1,0,0,0,0,0,0,0\n"),
            "e.csv:2: not a row of numbers");
  EXPECT_EQ(error(header + "0,1,0,0,0,0,0,0,0,0,0,0,0,1,0.1,0,0,0,0,0,0,y\n"),
            "e.csv:2: not a row of numbers");
  EXPECT_EQ(EpisodeLog::parse_csv(header, "e.csv").rows().size(), 0u);
}

TEST(StepLogTest, OneRowPerStep) {
  StepLog steps;
  steps.add(3, {.step = 7,
                .time_s = 0.8,
                .speed = 19.5,
                .acceleration = -1.25,
                .steering = 0.02,
                .centre_offset = -0.5,
                .ttc_current = 4,
                .ttc_target = 10,
                .lane = 1,
                .target_lane = 2,
                .collision = true,
                .scoring_reward = 0.75,
                .safety = {.risk_high = 0.5,
                           .risk_low = 0.25,
                           .high_corrected = true,
                           .low_corrected = false,
                           .stop = true}});
  EXPECT_EQ(steps.rows(), 1);
  EXPECT_EQ(steps.csv(),
            "episode,step,time_s,speed,acceleration,steering,centre_offset,CDD,TTC_C,TTC_T,lane,"
            "target_lane,collision,reward,K_h,K_l,high_corrected,low_corrected,safety_stop\n"
            "3,7,0.8,19.5,-1.25,0.02,-0.5,0.5,4,10,1,2,1,0.75,0.5,0.25,1,0,1\n");

  const std::filesystem::path path = testing::scratch_dir() / "steps.csv";
  steps.write_csv(path);
  EXPECT_EQ(testing::read_file(path), steps.csv());
}

}  // namespace
}  // namespace mthrl::metrics
