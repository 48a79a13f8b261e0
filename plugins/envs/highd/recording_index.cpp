#include "recording_index.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <stdexcept>

#include "mthrl/highd/geometry.hpp"
#include "mthrl/highd/io.hpp"
#include "mthrl/rl/rng.hpp"

namespace highd {
namespace {

using mthrl::highd::Recording;
using mthrl::highd::TrackMeta;
using mthrl::highd::VehicleClass;

// The recording ids with a tracks file in `dir`, ascending.
std::vector<int> recording_ids(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw std::invalid_argument(fmt::format("highd: {} is not a directory", dir.string()));
  }
  static const std::regex pattern(R"((\d+)_tracks\.csv)");
  std::vector<int> ids;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, pattern)) ids.push_back(std::stoi(m[1].str()));
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

bool qualifies(const TrackMeta& t, const HighdConfig& config) {
  const bool class_ok =
      config.ego_class == EgoClass::kAny ||
      (config.ego_class == EgoClass::kCar) == (t.vehicle_class == VehicleClass::kCar);
  return class_ok && t.traveled_distance >= config.min_traversal && t.num_frames >= 2;
}

}  // namespace

RecordingIndex::RecordingIndex(const HighdConfig& config)
    : dir_(config.path), cache_size_(config.cached_recordings) {
  std::vector<int> ids = recording_ids(dir_);
  if (config.recording > 0) {
    if (std::find(ids.begin(), ids.end(), config.recording) == ids.end()) {
      throw std::invalid_argument(
          fmt::format("highd: no recording {} ({}_tracks.csv) in {}", config.recording,
                      mthrl::highd::recording_prefix(config.recording), dir_.string()));
    }
    ids = {config.recording};
  }
  if (ids.empty()) {
    throw std::invalid_argument(
        fmt::format("highd: no recording (XX_tracks.csv) in {}", dir_.string()));
  }
  for (int id : ids) {
    const Recording list = mthrl::highd::read_track_list(mthrl::highd::recording_files(dir_, id));
    if (config.ego > 0) {
      if (config.ego > static_cast<int>(list.tracks.size())) {
        throw std::invalid_argument(fmt::format("highd: recording {} has no track {} (ids 1..{})",
                                                id, config.ego, list.tracks.size()));
      }
      fixed_ = {id, config.ego};
    }
    for (const TrackMeta& t : list.tracks) {
      if (qualifies(t, config)) candidates_.push_back({id, t.id});
    }
  }
  if (fixed_.track == 0 && candidates_.empty()) {
    throw std::invalid_argument(fmt::format(
        "highd: no track in {} qualifies as an ego (class {}, traveledDistance >= {} m)",
        dir_.string(), config.ego_class == EgoClass::kCar ? "car" : "truck or any",
        config.min_traversal));
  }
}

EgoChoice RecordingIndex::choose(std::uint64_t seed) const {
  if (fixed_.track > 0) return fixed_;
  mthrl::rl::Rng random(seed);
  return candidates_[random.uniform_index(candidates_.size())];
}

std::shared_ptr<const LoadedRecording> RecordingIndex::load(int recording) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it) {
    if (it->first == recording) {
      cache_.splice(cache_.begin(), cache_, it);
      return cache_.front().second;
    }
  }
  auto loaded = std::make_shared<LoadedRecording>();
  loaded->recording = mthrl::highd::read_recording(mthrl::highd::recording_files(dir_, recording));
  mthrl::highd::section_extent(loaded->recording, &loaded->x_low, &loaded->x_high);
  cache_.emplace_front(recording, loaded);
  if (static_cast<int>(cache_.size()) > cache_size_) cache_.pop_back();
  return loaded;
}

}  // namespace highd
