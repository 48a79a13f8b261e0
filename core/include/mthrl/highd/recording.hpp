#pragma once
// A highD recording in memory: the rows of its three CSV files (XX_recordingMeta.csv,
// XX_tracksMeta.csv, XX_tracks.csv), field for field, in the units and image frame of the format
// (x to the right, y DOWN, metres; (x, y) is the upper-left corner of the bounding box; `width` is
// the box's extent along x, i.e. the vehicle's LENGTH, `height` its WIDTH).
//
// The format, as the platform reads and writes it (read_recording, write_recording):
//   - frames are 1-based at `frameRate` (25) Hz; the last frame is round(duration * frameRate);
//   - tracksMeta ids are 1..N in row order; tracks.csv holds, for id 1, 2, ... N in that order,
//     one row per frame from initialFrame to finalFrame without gaps;
//   - drivingDirection 1: upper lanes, moving towards -x; 2: lower lanes, towards +x;
//   - lane markings are ascending image y values, outer edges included; laneId counts lanes from
//     1 at the top, the strip above the first marking and the median included (see geometry.hpp);
//   - neighbour ids are 0 for none; "left" is towards the median.
// The columns of each file, in file order, are listed once by the visit() functions below, which
// the reader and the writer both walk.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "mthrl/export.hpp"

namespace mthrl::highd {

// How a real-valued column is written: 2 decimals (the format's default), or scientific
// notation (`duration`, as the real files write it).
enum class Notation { kFixed, kScientific };

enum class VehicleClass { kCar, kTruck };

struct RecordingMeta {
  int id = 1;
  int frame_rate = 25;
  int location_id = 1;
  double speed_limit = -1;  // [m/s]; -1 = none
  std::string month = "01.2026", week_day = "Mon", start_time = "00:00";
  double duration = 0;               // [s]
  double total_driven_distance = 0;  // sum of traveledDistance [m]
  double total_driven_time = 0;      // sum of (numFrames - 1) / frameRate [s]
  int num_vehicles = 0, num_cars = 0, num_trucks = 0;
  std::vector<double> upper_lane_markings, lower_lane_markings;  // ascending image y [m]

  template <class Self, class F>
  static void visit(Self& m, F&& f) {
    f("id", m.id), f("frameRate", m.frame_rate), f("locationId", m.location_id);
    f("speedLimit", m.speed_limit), f("month", m.month), f("weekDay", m.week_day);
    f("startTime", m.start_time), f("duration", m.duration, Notation::kScientific);
    f("totalDrivenDistance", m.total_driven_distance);
    f("totalDrivenTime", m.total_driven_time), f("numVehicles", m.num_vehicles);
    f("numCars", m.num_cars), f("numTrucks", m.num_trucks);
    f("upperLaneMarkings", m.upper_lane_markings), f("lowerLaneMarkings", m.lower_lane_markings);
  }
};

struct TrackMeta {
  int id = 0;
  double width = 0, height = 0;  // bounding box along x (length) and y (width) [m]
  int initial_frame = 0, final_frame = 0, num_frames = 0;
  VehicleClass vehicle_class = VehicleClass::kCar;
  int driving_direction = 2;
  double traveled_distance = 0;                                        // [m]
  double min_x_velocity = 0, max_x_velocity = 0, mean_x_velocity = 0;  // magnitudes [m/s]
  double min_dhw = -1, min_thw = -1, min_ttc = -1;                     // -1: never valid
  int num_lane_changes = 0;

  template <class Self, class F>
  static void visit(Self& t, F&& f) {
    f("id", t.id), f("width", t.width), f("height", t.height);
    f("initialFrame", t.initial_frame), f("finalFrame", t.final_frame);
    f("numFrames", t.num_frames), f("class", t.vehicle_class);
    f("drivingDirection", t.driving_direction), f("traveledDistance", t.traveled_distance);
    f("minXVelocity", t.min_x_velocity), f("maxXVelocity", t.max_x_velocity);
    f("meanXVelocity", t.mean_x_velocity), f("minDHW", t.min_dhw), f("minTHW", t.min_thw);
    f("minTTC", t.min_ttc), f("numLaneChanges", t.num_lane_changes);
  }
};

// One row of XX_tracks.csv: one vehicle in one frame.
struct TrackRow {
  int frame = 0, id = 0;
  double x = 0, y = 0, width = 0, height = 0;  // upper-left corner and box [m]
  double x_velocity = 0, y_velocity = 0;       // signed, image frame [m/s]
  double x_acceleration = 0, y_acceleration = 0;
  double front_sight_distance = 0, back_sight_distance = 0;  // centre to the section's ends [m]
  double dhw = 0, thw = 0, ttc = 0;  // to the preceding vehicle; 0 if none (or, ttc, not closing)
  double preceding_x_velocity = 0;
  int preceding_id = 0, following_id = 0;
  int left_preceding_id = 0, left_alongside_id = 0, left_following_id = 0;
  int right_preceding_id = 0, right_alongside_id = 0, right_following_id = 0;
  int lane_id = 0;

  template <class Self, class F>
  static void visit(Self& r, F&& f) {
    f("frame", r.frame), f("id", r.id), f("x", r.x), f("y", r.y), f("width", r.width);
    f("height", r.height), f("xVelocity", r.x_velocity), f("yVelocity", r.y_velocity);
    f("xAcceleration", r.x_acceleration), f("yAcceleration", r.y_acceleration);
    f("frontSightDistance", r.front_sight_distance);
    f("backSightDistance", r.back_sight_distance), f("dhw", r.dhw), f("thw", r.thw);
    f("ttc", r.ttc), f("precedingXVelocity", r.preceding_x_velocity);
    f("precedingId", r.preceding_id), f("followingId", r.following_id);
    f("leftPrecedingId", r.left_preceding_id), f("leftAlongsideId", r.left_alongside_id);
    f("leftFollowingId", r.left_following_id), f("rightPrecedingId", r.right_preceding_id);
    f("rightAlongsideId", r.right_alongside_id), f("rightFollowingId", r.right_following_id);
    f("laneId", r.lane_id);
  }
};

struct Recording {
  RecordingMeta meta;
  std::vector<TrackMeta> tracks;       // tracks[i].id == i + 1
  std::vector<TrackRow> rows;          // grouped by id, frames ascending
  std::vector<std::size_t> first_row;  // tracks[i]'s rows start at rows[first_row[i]]

  // The rows of tracks[index] (numFrames of them).
  std::span<const TrackRow> rows_of(std::size_t index) const {
    return {rows.data() + first_row[index], static_cast<std::size_t>(tracks[index].num_frames)};
  }
};

// "01" for id 1: the two-digit prefix of a recording's file names.
MTHRL_API std::string recording_prefix(int id);

}  // namespace mthrl::highd
