#pragma once
// Reading and writing highD recordings (the three CSV files of recording.hpp).
//
// read_recording validates everything it reads and stops at the first problem with a
// RecordingError naming the file, the row (1-based line number, the header is row 1) and the
// column (1-based, with its name):
//   - headers: the exact column names, in order;
//   - every row: the column count, and each cell's type (integer, real, `Car`/`Truck`, lane
//     markings: at least two ascending reals separated by `;`);
//   - recordingMeta: exactly one data row, frameRate > 0, numVehicles = the rows of tracksMeta;
//   - tracksMeta: ids 1..N in order, positive sizes, 1 <= initialFrame <= finalFrame <= the last
//     frame round(duration * frameRate), numFrames = finalFrame - initialFrame + 1,
//     drivingDirection 1 or 2;
//   - tracks: for each id of tracksMeta in order, one row per frame from its initialFrame to its
//     finalFrame (frame continuity and id consistency), nothing after the last; laneId one of
//     the lanes of the vehicle's driving direction.
// write_recording writes every column of a Recording in the format (2 decimals; duration in
// scientific notation), so that read_recording(write_recording(r)) gives r rounded to 2 decimals.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "mthrl/export.hpp"
#include "mthrl/highd/recording.hpp"

namespace mthrl::highd {

// A malformed recording: what is wrong, where. An std::invalid_argument, so the host reports it
// as bad input (exit status 2).
class MTHRL_API RecordingError : public std::invalid_argument {
 public:
  RecordingError(std::string file, int row, int column, const std::string& problem);
  const std::string& file() const { return file_; }
  int row() const { return row_; }        // 0 when the problem is the whole file
  int column() const { return column_; }  // 0 when the problem is the whole row

 private:
  std::string file_;
  int row_, column_;
};

// The three files of recording `id` in `dir` (dir/XX_tracks.csv, ...).
struct RecordingFiles {
  std::filesystem::path tracks, tracks_meta, recording_meta;
};
MTHRL_API RecordingFiles recording_files(const std::filesystem::path& dir, int id);

// Loads and validates a recording; RecordingError when a file is missing or malformed.
MTHRL_API Recording read_recording(const RecordingFiles& files);

// recordingMeta and tracksMeta only (rows left empty), validated as above: what an index of a
// directory of recordings reads to choose an episode without loading the tracks.
MTHRL_API Recording read_track_list(const RecordingFiles& files);

// The same from the files' contents; `files` only names them in errors. (The fuzz target's
// entry point.)
MTHRL_API Recording parse_recording(std::string_view tracks, std::string_view tracks_meta,
                                    std::string_view recording_meta, const RecordingFiles& files);

// Writes the three files of `recording` into `dir` (created if needed), named after meta.id.
MTHRL_API void write_recording(const Recording& recording, const std::filesystem::path& dir);

}  // namespace mthrl::highd
