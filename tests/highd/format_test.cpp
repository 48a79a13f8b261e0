// The highD format: write and read back, the consistency relations of derived columns, a
// RecordingError at the right file, row and column for each malformed case, and the lane
// conventions of 2+2 and 3+3 layouts in both driving directions.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mthrl/highd/geometry.hpp"
#include "mthrl/highd/io.hpp"
#include "recording_builder.hpp"
#include "support/test_paths.hpp"

namespace mthrl::highd {
namespace {

using testing::make_recording;
using testing::Mover;

// Two vehicles per direction on 2+2 lanes: a leader and a faster follower in lane 0, and one in
// lane 1 alongside the follower at the start.
Recording sample() {
  return make_recording(2, {{2, 0, 50, 30, 1, 100},
                            {2, 0, 20, 34, 1, 100},
                            {2, 1, 21, 30, 1, 100},
                            {1, 0, 350, -32, 10, 80},
                            {1, 1, 380, -28, 10, 80, VehicleClass::kTruck}});
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Texts {
  std::string tracks, tracks_meta, recording_meta;
};

Texts texts_of(const Recording& r) {
  const std::filesystem::path dir = mthrl::testing::scratch_dir();
  write_recording(r, dir);
  const RecordingFiles f = recording_files(dir, r.meta.id);
  return {slurp(f.tracks), slurp(f.tracks_meta), slurp(f.recording_meta)};
}

const RecordingFiles kNames{"01_tracks.csv", "01_tracksMeta.csv", "01_recordingMeta.csv"};

Recording parse(const Texts& t) {
  return parse_recording(t.tracks, t.tracks_meta, t.recording_meta, kNames);
}

// Replaces the first occurrence of `from` after line `line` (0-based) of `text`.
std::string edit(std::string text, int line, const std::string& from, const std::string& to) {
  std::size_t at = 0;
  for (int i = 0; i < line; ++i) at = text.find('\n', at) + 1;
  const std::size_t hit = text.find(from, at);
  EXPECT_NE(hit, std::string::npos) << from;
  return text.replace(hit, from.size(), to);
}

// The error parse() gives for `t`, as "file:row:column".
std::string where(const Texts& t) {
  try {
    parse(t);
  } catch (const RecordingError& e) {
    return e.file() + ":" + std::to_string(e.row()) + ":" + std::to_string(e.column());
  }
  return "no error";
}

TEST(HighdFormat, WritesEveryColumnAndReadsItBack) {
  const Recording r = sample();
  const Recording back = parse(texts_of(r));
  ASSERT_EQ(back.rows.size(), r.rows.size());
  ASSERT_EQ(back.tracks.size(), r.tracks.size());
  EXPECT_EQ(back.meta.upper_lane_markings, r.meta.upper_lane_markings);
  EXPECT_NEAR(back.meta.duration, 20, 1e-9);
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    EXPECT_NEAR(back.rows[i].x, r.rows[i].x, 0.005 + 1e-9);
    EXPECT_EQ(back.rows[i].lane_id, r.rows[i].lane_id);
    EXPECT_EQ(back.rows[i].preceding_id, r.rows[i].preceding_id);
  }
  EXPECT_EQ(back.tracks[4].vehicle_class, VehicleClass::kTruck);
}

TEST(HighdFormat, DerivedColumnsKeepTheConsistencyRelations) {
  const Recording r = sample();
  std::size_t rows = 0;
  double time = 0, distance = 0;
  for (const TrackMeta& t : r.tracks) {
    rows += static_cast<std::size_t>(t.num_frames);
    time += (t.num_frames - 1) / 25.0;
    distance += t.traveled_distance;
    EXPECT_EQ(t.num_frames, t.final_frame - t.initial_frame + 1);
  }
  EXPECT_EQ(r.rows.size(), rows);
  EXPECT_EQ(r.meta.num_vehicles, 5);
  EXPECT_EQ(r.meta.num_cars, 4);
  EXPECT_EQ(r.meta.num_trucks, 1);
  EXPECT_DOUBLE_EQ(r.meta.total_driven_time, time);
  EXPECT_DOUBLE_EQ(r.meta.total_driven_distance, distance);
  // Frame 1, direction 2: vehicle 2 follows 1 in lane 0 (laneId 5); 3 is alongside in lane 1,
  // which is to the right (laneId 6).
  const TrackRow& follower = r.rows_of(1)[0];
  EXPECT_EQ(follower.lane_id, 5);
  EXPECT_EQ(follower.preceding_id, 1);
  EXPECT_EQ(follower.right_alongside_id, 3);
  EXPECT_EQ(follower.left_alongside_id, 0);
  EXPECT_EQ(r.rows_of(0)[0].following_id, 2);
  EXPECT_EQ(r.rows_of(2)[0].left_alongside_id, 2);
  EXPECT_NEAR(follower.dhw, 30 - 4.5, 1e-9);
  EXPECT_NEAR(follower.thw, (30 - 4.5) / 34, 1e-9);
  EXPECT_NEAR(follower.ttc, (30 - 4.5) / 4, 1e-9);
  EXPECT_DOUBLE_EQ(follower.preceding_x_velocity, 30);
  EXPECT_NEAR(follower.front_sight_distance + follower.back_sight_distance, 400, 1e-9);
  // Direction 1 moves towards -x: laneId 3 is lane 0 (next to the median), its left is laneId 4
  // (none on 2+2), its right laneId 2.
  const TrackRow& upper = r.rows_of(3)[0];
  EXPECT_EQ(upper.lane_id, 3);
  EXPECT_EQ(r.rows_of(4)[0].lane_id, 2);
  EXPECT_EQ(upper.right_following_id, 5);  // the truck is behind (larger x) in the right lane
  EXPECT_NEAR(upper.front_sight_distance, 350, 1e-9);  // ahead is towards x = 0
  EXPECT_EQ(r.tracks[1].min_ttc > 0, true);
  EXPECT_EQ(r.tracks[0].min_dhw, -1);  // the leader never has a preceding vehicle
}

TEST(HighdFormat, LaneIdsOfTwoPlusTwoAndThreePlusThree) {
  const Recording two = make_recording(2, {});
  EXPECT_EQ(lane_count(two.meta, 1), 2);
  EXPECT_EQ(lane_id(two.meta, 1, 0), 3);  // next to the median
  EXPECT_EQ(lane_id(two.meta, 1, 1), 2);  // rightmost
  EXPECT_EQ(lane_id(two.meta, 2, 0), 5);
  EXPECT_EQ(lane_id(two.meta, 2, 1), 6);
  EXPECT_EQ(lane_index(two.meta, 2, 4), -1);  // the median strip is no lane
  EXPECT_EQ(lane_index(two.meta, 1, 4), -1);
  const Recording three = make_recording(3, {});
  const int upper[] = {4, 3, 2}, lower[] = {6, 7, 8};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(lane_id(three.meta, 1, k), upper[k]);
    EXPECT_EQ(lane_id(three.meta, 2, k), lower[k]);
    EXPECT_EQ(lane_index(three.meta, 1, upper[k]), k);
    EXPECT_EQ(lane_index(three.meta, 2, lower[k]), k);
  }
  EXPECT_EQ(lane_index(three.meta, 2, 5), -1);
  EXPECT_EQ(lane_index(three.meta, 1, 1), -1);
}

TEST(HighdFormat, BothDirectionsNormaliseByRotationNotMirror) {
  for (int lanes : {2, 3}) {
    const Recording r = make_recording(lanes, {});
    for (int direction : {1, 2}) {
      const DirectionFrame f(r.meta, direction, 0, 400);
      ASSERT_EQ(f.lane_count(), lanes);
      EXPECT_DOUBLE_EQ(f.lane_centre(0), 0);
      for (int k = 1; k < lanes; ++k) {
        EXPECT_DOUBLE_EQ(f.lane_centre(k), 4.0 * k);  // y grows to the driver's right
        EXPECT_EQ(f.lane_at(f.lane_centre(k)), k);
      }
      // The image centre of lane k of this direction maps to lane k's centreline, and the
      // section's entry to x = 0.
      const std::vector<double>& m =
          direction == 1 ? r.meta.upper_lane_markings : r.meta.lower_lane_markings;
      for (int k = 0; k < lanes; ++k) {
        const std::size_t top =
            direction == 1 ? static_cast<std::size_t>(lanes - 1 - k) : static_cast<std::size_t>(k);
        double x = 0, y = 0;
        f.to_frame(direction == 1 ? 400 : 0, (m[top] + m[top + 1]) / 2, &x, &y);
        EXPECT_NEAR(x, 0, 1e-12);
        EXPECT_NEAR(y, f.lane_centre(k), 1e-12);
        double ix = 0, iy = 0;
        f.to_image(x, y, &ix, &iy);
        EXPECT_NEAR(iy, (m[top] + m[top + 1]) / 2, 1e-12);
      }
      // Travel is towards +x: a direction-1 velocity (-x in the image) turns positive.
      EXPECT_EQ(f.sign() * (direction == 1 ? -30.0 : 30.0), 30.0);
    }
  }
}

// --- Malformed recordings: each gives file, row and column --------------------------------------

TEST(HighdFormatErrors, Headers) {
  const Texts good = texts_of(sample());
  Texts t = good;
  t.tracks = edit(t.tracks, 0, "xVelocity", "xVel");
  EXPECT_EQ(where(t), "01_tracks.csv:1:7");
  t = good;
  t.tracks_meta = edit(t.tracks_meta, 0, ",numLaneChanges", "");
  EXPECT_EQ(where(t), "01_tracksMeta.csv:1:16");  // the missing column
  t = good;
  t.recording_meta = edit(t.recording_meta, 0, "lowerLaneMarkings", "lowerLaneMarkings,extra");
  EXPECT_EQ(where(t), "01_recordingMeta.csv:1:16");
  t = good;
  t.tracks = "";
  EXPECT_EQ(where(t), "01_tracks.csv:0:0");
}

TEST(HighdFormatErrors, ColumnCountAndTypes) {
  const Texts good = texts_of(sample());
  Texts t = good;
  t.tracks = edit(t.tracks, 3, ",5\n", "\n");  // row 4 loses its laneId
  EXPECT_EQ(where(t), "01_tracks.csv:4:25");
  t = good;
  t.tracks = edit(t.tracks, 2, ",5\n", ",5,1\n");
  EXPECT_EQ(where(t), "01_tracks.csv:3:26");
  t = good;
  t.tracks = edit(t.tracks, 1, "1,1,", "1,one,");
  EXPECT_EQ(where(t), "01_tracks.csv:2:2");
  t = good;
  t.tracks_meta = edit(t.tracks_meta, 5, "Truck", "Lorry");
  EXPECT_EQ(where(t), "01_tracksMeta.csv:6:7");
  t = good;
  t.recording_meta = edit(t.recording_meta, 1, ",25,", ",nan,");
  EXPECT_EQ(where(t), "01_recordingMeta.csv:2:2");
}

TEST(HighdFormatErrors, LaneMarkings) {
  const Texts good = texts_of(sample());
  Texts t = good;
  t.recording_meta = edit(t.recording_meta, 1, "8.00;12.00", "12.00;8.00");
  EXPECT_EQ(where(t), "01_recordingMeta.csv:2:14");
  t = good;
  t.recording_meta = edit(t.recording_meta, 1, "8.00;12.00", "8.00;;12.00");
  EXPECT_EQ(where(t), "01_recordingMeta.csv:2:14");
  t = good;
  t.recording_meta = edit(t.recording_meta, 1, "18.00;22.00;26.00", "18.00");
  EXPECT_EQ(where(t), "01_recordingMeta.csv:2:15");
}

TEST(HighdFormatErrors, FrameContinuityAndIds) {
  const Texts good = texts_of(sample());
  Texts t = good;
  t.tracks = edit(t.tracks, 5, "5,1,", "6,1,");  // frame 5 of id 1 written as 6: a gap
  EXPECT_EQ(where(t), "01_tracks.csv:6:1");
  t = good;
  t.tracks = edit(t.tracks, 101, "1,2,", "1,3,");  // id 2's first row claims id 3
  EXPECT_EQ(where(t), "01_tracks.csv:102:2");
  t = good;
  t.tracks_meta = edit(t.tracks_meta, 2, "2,", "7,");  // ids must be 1..N in order
  EXPECT_EQ(where(t), "01_tracksMeta.csv:3:1");
  t = good;
  t.tracks_meta = edit(t.tracks_meta, 1, ",1,100,100,", ",1,100,99,");
  EXPECT_EQ(where(t), "01_tracksMeta.csv:2:6");
  t = good;
  t.tracks_meta = edit(t.tracks_meta, 1, ",1,100,100,", ",1,900,900,");  // past the last frame
  EXPECT_EQ(where(t), "01_tracksMeta.csv:2:5");
  t = good;
  t.recording_meta = edit(t.recording_meta, 1, ",5,4,1,", ",6,4,1,");  // numVehicles
  EXPECT_EQ(where(t), "01_recordingMeta.csv:2:11");
  t = good;
  t.tracks += "81,5,1.00,1.00,15.00,2.50,-28.00,0.00,0.00,0.00,0,0,0,0,0,0,0,0,0,0,0,0,0,0,2\n";
  EXPECT_EQ(where(t), "01_tracks.csv:462:0");
  t = good;
  t.tracks = t.tracks.substr(0, t.tracks.rfind('\n', t.tracks.size() - 2) + 1);  // last row lost
  EXPECT_EQ(where(t), "01_tracks.csv:461:0");
}

TEST(HighdFormatErrors, LaneIdOfTheWrongDirection) {
  Texts t = texts_of(sample());
  t.tracks = edit(t.tracks, 1, ",5\n", ",2\n");  // direction 2 on an upper lane
  EXPECT_EQ(where(t), "01_tracks.csv:2:25");
  t.tracks = edit(t.tracks, 1, ",2\n", ",4\n");  // the median strip
  EXPECT_EQ(where(t), "01_tracks.csv:2:25");
}

TEST(HighdFormatErrors, MissingFileIsNamed) {
  const std::filesystem::path dir = mthrl::testing::scratch_dir();
  try {
    read_recording(recording_files(dir, 7));
    FAIL() << "no error";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.file(), (dir / "07_recordingMeta.csv").string());
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace mthrl::highd
