// libFuzzer target for the highD recording reader (mthrl/highd/io.hpp). An input is the three
// files, recordingMeta, tracksMeta and tracks, in that order, separated by a line "--8<--"
// (fuzz/corpus/highd_reader/ holds examples). The reader must either return a recording or throw
// RecordingError; any other exception, crash or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mthrl/highd/io.hpp"

namespace {

// The next part of `rest` up to the separator, which is consumed.
std::string_view next_part(std::string_view& rest) {
  constexpr std::string_view kSeparator = "\n--8<--\n";
  const std::size_t at = rest.find(kSeparator);
  const std::string_view part = rest.substr(0, at);
  rest = at == std::string_view::npos ? std::string_view() : rest.substr(at + kSeparator.size());
  return part;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  const std::string_view recording_meta = next_part(rest);
  const std::string_view tracks_meta = next_part(rest);
  const std::string_view tracks = next_part(rest);
  try {
    const mthrl::highd::Recording r = mthrl::highd::parse_recording(
        tracks, tracks_meta, recording_meta,
        {"01_tracks.csv", "01_tracksMeta.csv", "01_recordingMeta.csv"});
    // A recording that passed validation keeps the invariants its users index by.
    std::size_t rows = 0;
    for (std::size_t k = 0; k < r.tracks.size(); ++k) {
      if (r.tracks[k].id != static_cast<int>(k) + 1 || r.first_row[k] != rows) __builtin_trap();
      rows += static_cast<std::size_t>(r.tracks[k].num_frames);
    }
    if (rows != r.rows.size()) __builtin_trap();
  } catch (const mthrl::highd::RecordingError&) {
  }
  return 0;
}
