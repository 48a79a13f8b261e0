// read_recording / parse_recording: the three files, each validated against the format and the
// files read before it (recordingMeta, then tracksMeta, then tracks).

#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "csv_cursor.hpp"
#include "mthrl/highd/geometry.hpp"
#include "mthrl/highd/io.hpp"

namespace mthrl::highd {
namespace {

using detail::column_names;
using detail::CsvCursor;

// 1-based column of `name` in T's file.
template <class T>
int column_of(const char* name) {
  const std::vector<std::string> names = column_names<T>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i) + 1;
  }
  return 0;
}

// Reads the current line of `cursor` into a T, cell by cell, checking the column count.
template <class T>
T read_row(CsvCursor& cursor) {
  T row{};
  T::visit(row, [&](const char* name, auto& field, Notation = Notation::kFixed) {
    cursor.read(name, field);
  });
  cursor.end_of_row();
  return row;
}

void open_header(CsvCursor& cursor, const std::vector<std::string>& names) {
  if (!cursor.next_line()) cursor.fail(0, "empty file (no header)");
  cursor.expect_header(names);
}

RecordingMeta parse_recording_meta(CsvCursor& c) {
  open_header(c, column_names<RecordingMeta>());
  if (!c.next_line()) c.fail(0, "no data row");
  RecordingMeta meta = read_row<RecordingMeta>(c);
  if (meta.frame_rate <= 0) {
    c.fail(column_of<RecordingMeta>("frameRate"), "frameRate must be > 0");
  }
  if (!(meta.duration > 0)) c.fail(column_of<RecordingMeta>("duration"), "duration must be > 0");
  if (c.next_line()) c.fail(0, "more than one data row");
  return meta;
}

std::vector<TrackMeta> parse_tracks_meta(CsvCursor& c, const RecordingMeta& meta,
                                         const std::string& meta_file) {
  open_header(c, column_names<TrackMeta>());
  const int last_frame = static_cast<int>(std::lround(meta.duration * meta.frame_rate));
  std::vector<TrackMeta> tracks;
  while (c.next_line()) {
    const TrackMeta t = read_row<TrackMeta>(c);
    auto at = [&](const char* name) { return column_of<TrackMeta>(name); };
    const int want = static_cast<int>(tracks.size()) + 1;
    if (t.id != want)
      c.fail(at("id"), fmt::format("id {}: expected {} (ids 1..N in order)", t.id, want));
    if (!(t.width > 0)) c.fail(at("width"), "width must be > 0");
    if (!(t.height > 0)) c.fail(at("height"), "height must be > 0");
    if (t.initial_frame < 1) c.fail(at("initialFrame"), "initialFrame must be >= 1");
    if (t.final_frame < t.initial_frame || t.final_frame > last_frame) {
      c.fail(at("finalFrame"), fmt::format("finalFrame {} outside [initialFrame {}, last frame {}]",
                                           t.final_frame, t.initial_frame, last_frame));
    }
    if (t.num_frames != t.final_frame - t.initial_frame + 1) {
      c.fail(at("numFrames"), fmt::format("numFrames {} != finalFrame - initialFrame + 1 = {}",
                                          t.num_frames, t.final_frame - t.initial_frame + 1));
    }
    if (t.driving_direction != 1 && t.driving_direction != 2) {
      c.fail(at("drivingDirection"), "drivingDirection must be 1 or 2");
    }
    if (lane_count(meta, t.driving_direction) < 1) {
      c.fail(at("drivingDirection"), "its direction has no lanes (lane markings)");
    }
    tracks.push_back(t);
  }
  if (static_cast<int>(tracks.size()) != meta.num_vehicles) {
    throw RecordingError(meta_file, 2, column_of<RecordingMeta>("numVehicles"),
                         fmt::format("numVehicles {}, but {} has {} vehicles", meta.num_vehicles,
                                     c.file(), tracks.size()));
  }
  return tracks;
}

void parse_tracks(CsvCursor& c, Recording& r) {
  open_header(c, column_names<TrackRow>());
  std::size_t total = 0;
  for (const TrackMeta& t : r.tracks) total += static_cast<std::size_t>(t.num_frames);
  r.rows.reserve(total);
  r.first_row.reserve(r.tracks.size());
  const int frame_column = column_of<TrackRow>("frame"), id_column = column_of<TrackRow>("id");
  const int lane_column = column_of<TrackRow>("laneId");
  for (const TrackMeta& t : r.tracks) {
    r.first_row.push_back(r.rows.size());
    for (int frame = t.initial_frame; frame <= t.final_frame; ++frame) {
      if (!c.next_line()) {
        throw RecordingError(
            c.file(), c.row() + 1, 0,
            fmt::format("ends before frame {} of id {} (tracksMeta: frames {}..{})", frame, t.id,
                        t.initial_frame, t.final_frame));
      }
      const TrackRow row = read_row<TrackRow>(c);
      if (row.id != t.id) {
        c.fail(id_column, fmt::format("id {}: expected id {} frame {} (rows grouped by id as in "
                                      "tracksMeta, frames without gaps)",
                                      row.id, t.id, frame));
      }
      if (row.frame != frame) {
        c.fail(frame_column, fmt::format("frame {} of id {}: expected frame {} (tracksMeta: "
                                         "frames {}..{}, without gaps)",
                                         row.frame, t.id, frame, t.initial_frame, t.final_frame));
      }
      if (lane_index(r.meta, t.driving_direction, row.lane_id) < 0) {
        c.fail(lane_column, fmt::format("laneId {} is not a lane of driving direction {}",
                                        row.lane_id, t.driving_direction));
      }
      r.rows.push_back(row);
    }
  }
  if (c.next_line()) c.fail(0, "rows after the last frame of the last id in tracksMeta");
}

// The whole file in one read (a stringstream copy would double the load time of 38 MB).
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw RecordingError(path.string(), 0, 0, "cannot open the file");
  std::string text(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (!in) throw RecordingError(path.string(), 0, 0, "cannot read the file");
  return text;
}

}  // namespace

RecordingError::RecordingError(std::string file, int row, int column, const std::string& problem)
    : std::invalid_argument(
          row == 0      ? fmt::format("{}: {}", file, problem)
          : column == 0 ? fmt::format("{}: row {}: {}", file, row, problem)
                        : fmt::format("{}: row {}, column {}: {}", file, row, column, problem)),
      file_(std::move(file)),
      row_(row),
      column_(column) {}

std::string recording_prefix(int id) { return fmt::format("{:02d}", id); }

RecordingFiles recording_files(const std::filesystem::path& dir, int id) {
  const std::string p = recording_prefix(id);
  return {dir / (p + "_tracks.csv"), dir / (p + "_tracksMeta.csv"),
          dir / (p + "_recordingMeta.csv")};
}

Recording parse_recording(std::string_view tracks, std::string_view tracks_meta,
                          std::string_view recording_meta, const RecordingFiles& files) {
  Recording r;
  CsvCursor meta_cursor(recording_meta, files.recording_meta.string());
  r.meta = parse_recording_meta(meta_cursor);
  CsvCursor tracks_meta_cursor(tracks_meta, files.tracks_meta.string());
  r.tracks = parse_tracks_meta(tracks_meta_cursor, r.meta, files.recording_meta.string());
  CsvCursor tracks_cursor(tracks, files.tracks.string());
  parse_tracks(tracks_cursor, r);
  return r;
}

Recording read_track_list(const RecordingFiles& files) {
  const std::string recording_meta = slurp(files.recording_meta);
  const std::string tracks_meta = slurp(files.tracks_meta);
  Recording r;
  CsvCursor meta_cursor(recording_meta, files.recording_meta.string());
  r.meta = parse_recording_meta(meta_cursor);
  CsvCursor tracks_meta_cursor(tracks_meta, files.tracks_meta.string());
  r.tracks = parse_tracks_meta(tracks_meta_cursor, r.meta, files.recording_meta.string());
  return r;
}

Recording read_recording(const RecordingFiles& files) {
  const std::string recording_meta = slurp(files.recording_meta);
  const std::string tracks_meta = slurp(files.tracks_meta);
  const std::string tracks = slurp(files.tracks);
  return parse_recording(tracks, tracks_meta, recording_meta, files);
}

}  // namespace mthrl::highd
