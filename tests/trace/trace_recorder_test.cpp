// TraceRecorder on a hand-built StraightRoadScene (3 lanes of 4 m, lane i centred at y = 4 i):
// the JSON holds what the format says, in world coordinates, compactly.

#include "mthrl/trace/trace_recorder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mthrl/testing/straight_road_scene.hpp"
#include "support/test_paths.hpp"

namespace mthrl::trace {
namespace {

using ::testing::HasSubstr;

testing::StraightRoadScene scene() {
  testing::StraightRoadScene s(3, 4.0);
  s.ego_state() = {.id = 0, .x = 10, .y = 4, .heading = 0.0125, .speed = 20};
  s.add_vehicle({.id = 3, .x = 40.5, .y = 8, .speed = 18.25, .crashed = true});
  s.refresh_lanes();
  return s;
}

TEST(TraceRecorder, HoldsTheRoadTheVehiclesThePathAndTheSafetyRecordOfEachStep) {
  auto road = scene();
  MotionGuidance g;
  g.frame = {.lane = 1, .s = 10, .r = 0, .time = 0};
  g.points = {{.x = 0, .y = 0}, {.x = 5, .y = 0.5}};
  TraceRecorder recorder;
  recorder.begin(road, 77);
  recorder.add_step(road, &g,
                    {.step = 0,
                     .time_s = 0.1,
                     .speed = 20,
                     .acceleration = -1.5,
                     .steering = 0.01,
                     .lane = 1,
                     .target_lane = 2,
                     .scoring_reward = 0.75,
                     .training_reward = -0.5,
                     .safety = {.risk_high = 0.25, .risk_low = 0.5, .low_corrected = true}});
  road.ego_state().x = 12;
  recorder.add_step(road, nullptr, {.step = 1, .time_s = 0.2, .lane = 1, .target_lane = 1});
  EXPECT_EQ(recorder.steps(), 2);

  const std::string json = recorder.json(road, {.tr = 1.5, .steps = 2, .time_s = 0.2});
  EXPECT_THAT(json, ::testing::StartsWith(
                        "{\"format\":\"mthrl-trace\",\"version\":1,\"seed\":77,\"vehicle_fields\":"
                        "[\"id\",\"x\",\"y\",\"heading\",\"speed\",\"length\",\"width\","
                        "\"crashed\"],\"road\":{\"lanes\":[{\"width\":4,\"centre\":[[-90,0],"));
  // Lane 2's centreline from 100 m behind the rearmost vehicle to 100 m past the frontmost.
  EXPECT_THAT(json, HasSubstr("{\"width\":4,\"centre\":[[-90,8],[-80.396,8],"));
  EXPECT_THAT(json, HasSubstr(",[140.5,8]]}]}"));
  // Step 1: both vehicles, the path in world coordinates, the action and the safety record.
  EXPECT_THAT(
      json,
      HasSubstr(
          "\"steps\":[{\"t\":0.1,\"vehicles\":[[0,10,4,0.013,20,5,2,0],"
          "[3,40.5,8,0,18.25,5,2,1]],\"path\":[[10,4],[15,4.5]],\"lane\":1,"
          "\"target_lane\":2,\"speed\":20,\"steering\":0.01,"
          "\"acceleration\":-1.5,\"reward\":0.75,\"training_reward\":-0.5,\"K_h\":0.25,\"K_l\":0.5,"
          "\"high_corrected\":0,\"low_corrected\":1,\"safety_stop\":0,"
          "\"collision\":0}"));
  // Step 2 without guidance: an empty path.
  EXPECT_THAT(json, HasSubstr("{\"t\":0.2,\"vehicles\":[[0,12,4,"));
  EXPECT_THAT(json, HasSubstr("\"path\":[],\"lane\":1,\"target_lane\":1"));
  EXPECT_THAT(json, HasSubstr("],\"metrics\":{\"TR\":1.5,\"DS\":0,"));
  EXPECT_THAT(json, ::testing::EndsWith(",\"safety_stops\":0}}\n"));

  const std::filesystem::path path = testing::scratch_dir() / "episode_0.json";
  recorder.write(path, road, {.tr = 1.5, .steps = 2, .time_s = 0.2});
  EXPECT_EQ(testing::read_file(path), json);
}

TEST(TraceRecorder, BeginForgetsTheLastEpisodeAndAStepNeedsOne) {
  auto road = scene();
  TraceRecorder recorder;
  EXPECT_THROW(recorder.add_step(road, nullptr, {}), std::logic_error);
  recorder.begin(road, 1);
  recorder.add_step(road, nullptr, {.time_s = 0.1});
  recorder.begin(road, 2);
  EXPECT_EQ(recorder.steps(), 0);
  EXPECT_THAT(recorder.json(road, {}), HasSubstr("\"seed\":2,"));
  EXPECT_THAT(recorder.json(road, {}), HasSubstr("\"steps\":[],"));
}

}  // namespace
}  // namespace mthrl::trace
