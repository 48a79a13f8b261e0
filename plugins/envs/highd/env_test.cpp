// The highd env on small synthetic recordings (tests/highd/recording_builder.hpp): configuration
// errors, seeding, the ego's start, neighbours from geometry, episode ends, collisions, and the
// reactive option.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "highd/recording_builder.hpp"
#include "highd_environment.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/highd/io.hpp"
#include "mthrl/nn/archive.hpp"
#include "support/read_keys.hpp"
#include "support/test_paths.hpp"

namespace highd {
namespace {

using mthrl::highd::VehicleClass;
using mthrl::highd::testing::make_recording;
using mthrl::highd::testing::Mover;

// Direction 2, 3+3 lanes: a leader, the ego (track 2) and a follower in lane 0, all at 30 m/s,
// 30 m apart; a car in lane 1; a truck and a car on the other carriageway. Every box stays within
// x in [7.75, 411.25], the section.
std::filesystem::path write_sample() {
  const std::filesystem::path dir = mthrl::testing::scratch_dir("recordings");
  mthrl::highd::write_recording(make_recording(3,
                                               {{2, 0, 100, 30, 1, 258},
                                                {2, 0, 40, 30, 1, 308},
                                                {2, 0, 10, 30, 1, 333},
                                                {2, 1, 60, 25, 1, 350},
                                                {1, 2, 395, -25, 1, 380, VehicleClass::kTruck},
                                                {1, 0, 390, -30, 1, 300}},
                                               20, 400),
                                dir);
  return dir;
}

HighdConfig sample_config(const std::filesystem::path& dir, int ego = 2) {
  HighdConfig c;
  c.path = dir.string();
  c.recording = 1;
  c.ego = ego;
  c.min_traversal = 300;
  return c;
}

TEST(HighdConfigKeys, PathIsRequiredAndAnEgoNeedsARecording) {
  EXPECT_THROW(mthrl::testing::read_keys(highd_keys(), "{}"), mthrl::ConfigError);
  EXPECT_THROW(mthrl::testing::read_keys(highd_keys(), "path: /x\nego: 3\n"), mthrl::ConfigError);
  const HighdConfig c = mthrl::testing::read_keys(highd_keys(), "path: /nowhere\n");
  EXPECT_EQ(c.path, "/nowhere");  // reading the keys touches no file
}

TEST(HighdEnv, BadDirectoryRecordingOrEgoIsBadInput) {
  const std::filesystem::path dir = write_sample();
  EXPECT_THROW(HighdEnvironment(sample_config(dir / "missing")), std::invalid_argument);
  HighdConfig c = sample_config(dir);
  c.recording = 2;
  HighdEnvironment no_recording(c);  // the first reset reads the directory
  EXPECT_THROW(no_recording.reset(0), std::invalid_argument);
  HighdEnvironment no_track(sample_config(dir, 7));
  EXPECT_THROW(no_track.reset(0), std::invalid_argument);
}

TEST(HighdEnv, EgoStartsAtItsLoggedStateAndNeighboursComeFromGeometry) {
  HighdEnvironment env(sample_config(write_sample()));
  env.reset(0);
  const mthrl::DrivingScene& s = env.scene();
  EXPECT_EQ(s.lane_count(), 3);
  EXPECT_DOUBLE_EQ(s.lane_width(0), 4.0);
  EXPECT_NEAR(s.ego().x, 40 - 7.75, 1e-9);  // the section starts at the first box's left edge
  EXPECT_NEAR(s.ego().y, 0, 1e-9);
  EXPECT_NEAR(s.ego().speed, 30, 1e-9);
  EXPECT_EQ(s.ego().lane, 0);
  EXPECT_EQ(s.ego().length, 4.5);
  ASSERT_EQ(s.vehicles().size(), 4u);  // the other carriageway is not replayed
  EXPECT_EQ(s.neighbour(0, mthrl::Side::kFront)->id, 1);
  EXPECT_EQ(s.neighbour(0, mthrl::Side::kRear)->id, 3);
  EXPECT_EQ(s.neighbour(1, mthrl::Side::kFront)->id, 4);
  EXPECT_FALSE(s.neighbour(1, mthrl::Side::kRear));
  EXPECT_FALSE(s.neighbour(-1, mthrl::Side::kFront));
  EXPECT_NEAR(s.ttc_to_leader(0, 10), 10, 1e-12);                // not closing
  EXPECT_NEAR(s.neighbour(1, mthrl::Side::kFront)->y, 4, 1e-9);  // to the driver's right
  std::vector<double> obs(env.spec().observation_size);
  env.observe(obs);
  EXPECT_EQ(obs[0], 0);
  EXPECT_EQ(obs[6 + 0], 1);  // front in the ego's lane
  EXPECT_NEAR(obs[6 + 1], 60, 1e-9);
  EXPECT_EQ(obs[6 + 24], 1);  // front right
  EXPECT_NEAR(obs[6 + 26], 4, 1e-9);
}

TEST(HighdEnv, DirectionOneIsTurnedNotMirrored) {
  HighdEnvironment env(sample_config(write_sample(), 6));
  env.reset(0);
  const mthrl::DrivingScene& s = env.scene();
  EXPECT_NEAR(s.ego().speed, 30, 1e-9);
  EXPECT_NEAR(s.ego().vx(), 30, 1e-9);  // towards +x
  EXPECT_EQ(s.ego().lane, 0);
  ASSERT_EQ(s.vehicles().size(), 2u);
  EXPECT_EQ(s.vehicles()[1].lane, 2);  // the truck keeps to the right, the outer lane
  EXPECT_EQ(s.vehicles()[1].length, 15);
}

TEST(HighdEnv, SectionEndTruncatesAndTheSameSeedGivesTheSameEpisode) {
  HighdEnvironment env(sample_config(write_sample()));
  env.reset(0);
  const std::vector<double> hold = {0, 0};
  mthrl::StepResult r;
  double last_x = 0;
  while (!(r = env.step(hold)).done()) last_x = env.scene().ego().x;
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_GE(env.scene().ego().x, env.traffic().frame().length());
  EXPECT_LT(last_x, env.traffic().frame().length());
  EXPECT_NEAR(env.traffic().frame().length(), 403.5, 0.01);
  EXPECT_NEAR(static_cast<double>(r.elapsed_steps), (403.5 - 32.25) / 30 * 10, 1);

  HighdConfig c = sample_config(write_sample(), -1);
  c.recording = 0;
  HighdEnvironment sampled(c);
  sampled.reset(5);
  const EgoChoice first = sampled.episode();
  sampled.reset(6);
  sampled.reset(5);
  EXPECT_EQ(sampled.episode().track, first.track);
  std::set<int> seen;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    sampled.reset(seed);
    seen.insert(sampled.episode().track);
  }
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3, 4, 6}));  // cars only; the truck is never the ego
}

// Braking hard in front of a follower: replayed, it drives into the ego; reactive, it brakes.
TEST(HighdEnv, ReactiveFollowersBrakeForTheEgo) {
  const std::filesystem::path dir = write_sample();
  for (bool reactive : {false, true}) {
    HighdConfig c = sample_config(dir);
    c.reactive = reactive;
    HighdEnvironment env(c);
    env.reset(0);
    mthrl::StepResult r;
    do {  // brake to about a stop, not into reverse
      const std::vector<double> brake = {0, env.scene().ego().speed > 1 ? -3.0 : 0.0};
      r = env.step(brake);
    } while (!r.done());
    EXPECT_EQ(r.terminated, !reactive);
    EXPECT_EQ(env.scene().violation().collision, !reactive);
    if (!reactive) {
      EXPECT_LT(r.reward, -9);  // the violation term
    }
  }
}

// What one step shows of the env: the observation, the reward, and every vehicle.
std::vector<double> snapshot(const HighdEnvironment& env, const mthrl::StepResult& r) {
  std::vector<double> out(env.spec().observation_size);
  env.observe(out);
  out.push_back(r.reward);
  out.push_back(r.terminated ? 1 : 0);
  for (const mthrl::VehicleState& v : env.scene().vehicles()) {
    out.insert(out.end(), {v.x, v.y, v.speed, v.heading, v.acceleration, double(v.lane)});
  }
  return out;
}

// Braking hard makes the follower react (the traffic's simulated part): the state saved then
// continues, in an env built from the same config, exactly as the original does.
TEST(HighdEnv, ASavedStateContinuesExactlyInAFreshEnv) {
  HighdConfig c = sample_config(write_sample());
  c.reactive = true;
  HighdEnvironment env(c);
  env.reset(0);
  const std::vector<double> brake = {0.01, -3.0};
  for (int i = 0; i < 15; ++i) env.step(brake);
  std::stringstream state;
  env.save_state(state);
  HighdEnvironment resumed(c);
  resumed.load_state(state);
  int steps = 0;
  for (mthrl::StepResult a, b; steps < 40 && !a.done(); ++steps) {
    const std::vector<double> action = {0.002 * steps, steps < 20 ? -3.0 : 1.0};
    a = env.step(action);
    b = resumed.step(action);
    ASSERT_EQ(snapshot(env, a), snapshot(resumed, b)) << "step " << steps;
  }
  EXPECT_GT(steps, 20);
}

TEST(HighdEnv, ABadStateIsReportedAndChangesNothing) {
  const std::filesystem::path dir = write_sample();
  HighdEnvironment env(sample_config(dir));
  env.reset(0);
  env.step(std::vector<double>{0, 1});
  std::stringstream state;
  env.save_state(state);
  std::string bytes = state.str();
  bytes[bytes.size() / 2] ^= 0x20;
  std::stringstream corrupt(bytes);
  HighdEnvironment other(sample_config(dir));
  other.reset(0);
  const double x = other.scene().ego().x;
  EXPECT_THROW(other.load_state(corrupt), mthrl::nn::ArchiveError);
  EXPECT_EQ(other.scene().ego().x, x);
  // A state of an episode whose recording is not in this env's directory.
  HighdConfig elsewhere = sample_config(mthrl::testing::scratch_dir("empty"));
  elsewhere.recording = 0;
  HighdEnvironment empty(elsewhere);
  std::stringstream good(state.str());
  EXPECT_THROW(empty.load_state(good), mthrl::nn::ArchiveError);
}

TEST(HighdScene, RectanglesOverlapOnTheirOwnAxes) {
  mthrl::VehicleState a, b;
  a.length = b.length = 4;
  a.width = b.width = 2;
  b.x = 3.9;
  EXPECT_TRUE(rectangles_overlap(a, b));
  b.x = 4.1;
  EXPECT_FALSE(rectangles_overlap(a, b));
  b.x = 3.5;
  EXPECT_TRUE(rectangles_overlap(a, b));
  b.heading = 1.5707963267948966;  // turned across: its extent along x shrinks to its width
  EXPECT_FALSE(rectangles_overlap(a, b));
  b.heading = 0, b.x = 0, b.y = 2.1;  // side by side
  EXPECT_FALSE(rectangles_overlap(a, b));
}

TEST(HighdRecordingIndex, LoadsARecordingOnce) {
  RecordingIndex index(sample_config(write_sample()));
  const auto first = index.load(1);
  EXPECT_EQ(index.load(1).get(), first.get());
  EXPECT_EQ(first->recording.tracks.size(), 6u);
}

}  // namespace
}  // namespace highd
