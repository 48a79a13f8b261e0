#pragma once
// The recordings of a directory, indexed once: their track lists (recordingMeta and tracksMeta,
// small files) are read when the index is made (the env's first reset), and give the ego
// candidates; the tracks are loaded on first use and kept, the `cached_recordings` most recently
// used at most, so that sampling an episode does not reload files.

#include <cstdint>
#include <filesystem>
#include <list>
#include <memory>
#include <vector>

#include "highd_config.hpp"
#include "mthrl/highd/recording.hpp"

namespace highd {

// A loaded recording and its section's extent along image x.
struct LoadedRecording {
  mthrl::highd::Recording recording;
  double x_low = 0, x_high = 0;
};

// An episode's ego: a track of a recording.
struct EgoChoice {
  int recording = 0;  // recording id
  int track = 0;      // track id
};

class RecordingIndex {
 public:
  // Reads the track lists of `config.recording` (or every recording) in `config.path`. Throws
  // std::invalid_argument (or RecordingError) for a missing directory, no recording, a configured
  // ego that does not exist, or no track that qualifies as an ego.
  explicit RecordingIndex(const HighdConfig& config);

  // The configured ego, or one of the candidates drawn with `seed`.
  EgoChoice choose(std::uint64_t seed) const;
  // The recording, loaded (and validated) on first use.
  std::shared_ptr<const LoadedRecording> load(int recording);

 private:
  std::filesystem::path dir_;
  int cache_size_;
  EgoChoice fixed_;  // fixed_.track > 0: the configured ego
  std::vector<EgoChoice> candidates_;
  std::list<std::pair<int, std::shared_ptr<const LoadedRecording>>> cache_;  // most recent first
};

}  // namespace highd
