// Reading traces back: what TraceRecorder writes reads back; every malformed or oversized trace
// is refused with one line naming the file, the place and the reason. With the bounded JSON
// reader underneath (io/json.hpp).

#include "mthrl/trace/trace_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "mthrl/io/json.hpp"
#include "mthrl/testing/straight_road_scene.hpp"
#include "mthrl/trace/trace_recorder.hpp"
#include "support/test_paths.hpp"

namespace mthrl::trace {
namespace {

using ::testing::HasSubstr;

std::string refusal(const std::string& text, const io::JsonLimits& limits = {}) {
  try {
    parse_trace(text, "t.json", limits);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

std::string recorded() {
  testing::StraightRoadScene road(3, 4.0);
  road.ego_state() = {.id = 0, .x = 10, .y = 4, .heading = 0.5, .speed = 20};
  road.add_vehicle({.id = 4, .x = 30, .y = 8, .speed = 15, .crashed = true});
  road.refresh_lanes();
  MotionGuidance g;
  g.frame = {.lane = 1, .s = 10, .r = 0, .time = 0};
  g.points = {{.x = 0, .y = 0}, {.x = 5, .y = 1}};
  TraceRecorder r;
  r.begin(road, 9);
  r.add_step(road, &g,
             {.time_s = 0.1,
              .speed = 20,
              .acceleration = 1,
              .steering = -0.02,
              .lane = 1,
              .target_lane = 2,
              .collision = true,
              .scoring_reward = 0.5,
              .training_reward = 0.25,
              .safety = {.risk_high = 0.125, .risk_low = 0.25, .high_corrected = true}});
  return r.json(road, {.tr = 3, .steps = 1, .time_s = 0.1});
}

TEST(TraceReader, ReadsBackWhatTheRecorderWrote) {
  const std::string text = recorded();
  const Trace t = parse_trace(text, "t.json");
  EXPECT_EQ(t.version, 1);
  EXPECT_EQ(t.seed, 9u);
  ASSERT_EQ(t.lanes.size(), 3u);
  EXPECT_EQ(t.lanes[2].width, 4.0);
  EXPECT_EQ(t.lanes[2].centre.front()[1], 8.0);
  ASSERT_EQ(t.steps.size(), 1u);
  const TraceStep& s = t.steps[0];
  EXPECT_EQ(s.t, 0.1);
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[1].id, 4);
  EXPECT_EQ(s.vehicles[1].x, 30.0);
  EXPECT_TRUE(s.vehicles[1].crashed);
  EXPECT_EQ(s.vehicles[0].heading, 0.5);
  ASSERT_EQ(s.path.size(), 2u);
  EXPECT_EQ(s.path[1][0], 15.0);
  EXPECT_EQ(s.path[1][1], 5.0);
  EXPECT_EQ(s.target_lane, 2);
  EXPECT_EQ(s.steering, -0.02);
  EXPECT_EQ(s.risk_low, 0.25);
  EXPECT_EQ(s.training_reward, 0.25);
  EXPECT_TRUE(s.high_corrected);
  EXPECT_FALSE(s.low_corrected);
  EXPECT_TRUE(s.collision);
  ASSERT_FALSE(t.metrics.empty());
  EXPECT_EQ(t.metrics.front(), std::pair(std::string("TR"), 3.0));

  const std::filesystem::path path = testing::scratch_dir() / "episode_0.json";
  std::ofstream(path) << text;
  EXPECT_EQ(read_trace_text(path), text);
  EXPECT_EQ(read_trace(path).steps[0].vehicles[1].speed, 15.0);
}

// The recorded trace with `from` replaced by `to` (once).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = recorded();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(TraceReader, RefusesEachMalformedTraceWithOneLine) {
  EXPECT_EQ(refusal(""), "t.json: byte 0: not a JSON value");
  EXPECT_EQ(refusal("{\"format\":"), "t.json: byte 10: not a JSON value");
  EXPECT_EQ(refusal("[1,2]"), "t.json: expected an object, got an array");
  EXPECT_EQ(refusal(edited("\"mthrl-trace\"", "\"other\"")), "t.json.format: not \"mthrl-trace\"");
  EXPECT_EQ(refusal(edited("\"version\":1", "\"version\":2")),
            "t.json.version: version 2, this build reads version 1");
  EXPECT_EQ(refusal(edited("\"crashed\"]", "\"broken\"]")),
            "t.json.vehicle_fields: not the fields id, x, y, heading, speed, length, width, "
            "crashed");
  EXPECT_EQ(refusal(edited("[4,30,8,0,15,5,2,1]", "[4,30,8,0,15,5,2]")),
            "t.json.steps[0].vehicles[1]: expected 8 values, got 7");
  EXPECT_EQ(refusal(edited("[4,30,8,0,15,5,2,1]", "[4,30,8,0,15,5,2,7]")),
            "t.json.steps[0].vehicles[1][7]: expected an integer in [0, 1], got 7");
  EXPECT_EQ(refusal(edited("\"target_lane\":2", "\"target_lane\":3")),
            "t.json.steps[0].target_lane: expected an integer in [0, 2], got 3");
  EXPECT_EQ(refusal(edited("\"K_l\":0.25,", "")), "t.json.steps[0]: no member \"K_l\"");
  EXPECT_EQ(refusal(edited("\"speed\":20,", "\"speed\":\"fast\",")),
            "t.json.steps[0].speed: expected a number, got a string");
  EXPECT_EQ(refusal(edited("\"path\":[[10,4],", "\"path\":[[10],")),
            "t.json.steps[0].path[0]: expected [x, y], got 1 values");
  EXPECT_THAT(refusal(recorded() + "x"), HasSubstr("text after the value"));
  EXPECT_THAT(refusal(edited("{\"t\":0.1,", "{\"t\":0.1,\"t\":0.2,")),
              HasSubstr("duplicate member \"t\""));
}

TEST(TraceReader, RefusesWhatExceedsTheLimits) {
  const std::string text = recorded();
  EXPECT_EQ(refusal(text, {.max_bytes = 100}),
            "t.json: " + std::to_string(text.size()) + " bytes exceeds the limit of 100");
  EXPECT_EQ(refusal(text, {.max_depth = 3}), "t.json: nesting deeper than the limit of 3");
  EXPECT_EQ(refusal(text, {.max_values = 50}), "t.json: more values than the limit of 50");
  // A file is refused by its size before it is read.
  const std::filesystem::path path = testing::scratch_dir() / "big.json";
  std::ofstream(path) << text;
  try {
    read_trace(path, {.max_bytes = 100});
    FAIL() << "read an oversized trace";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": "));
    EXPECT_THAT(e.what(), HasSubstr("exceeds the limit of 100"));
  }
}

TEST(Json, ParsesTheGrammarAndRefusesWhatIsNot) {
  const io::JsonValue v = io::parse_json(
      R"( {"a": [1, -2.5e3, 0.125, true, false, null], "s": "x\n\u00e9\ud83d\ude00\"", "o": {}} )",
      "j");
  ASSERT_EQ(v.member("a").items().size(), 6u);
  EXPECT_EQ(v.member("a").items()[1].number(), -2500.0);
  EXPECT_TRUE(v.member("a").items()[3].boolean());
  EXPECT_TRUE(v.member("a").items()[5].is_null());
  EXPECT_EQ(v.member("s").string(), "x\n\xc3\xa9\xf0\x9f\x98\x80\"");
  EXPECT_TRUE(v.member("o").members().empty());
  for (const char* bad : {"01", "1.", "-", "1e", "[1,]", "{\"a\" 1}", "\"\\x\"", "\"\x01\"",
                          "\"\\ud800\"", "nul", "1e999", "[1 2]", "\"abc"}) {
    EXPECT_THROW(io::parse_json(bad, "j"), std::runtime_error) << bad;
  }
}

}  // namespace
}  // namespace mthrl::trace
