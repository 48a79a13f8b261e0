#pragma once
// The saved state of a HighdEnvironment (its Env::save_state/load_state): the episode's ego
// (recording and track), the ego's bicycle state and last command, the step count and clock, the
// replayed traffic's dynamic part (which tracks react, their simulated states and desired speeds)
// and the vehicles of the last step. The recording itself is not in it: load_state reloads it by
// its id from the env's directory, and a state whose episode is not there does not load.

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "mthrl/driving/bicycle.hpp"
#include "mthrl/scene.hpp"
#include "recording_index.hpp"
#include "replay_traffic.hpp"

namespace highd {

struct HighdState {
  bool has_episode = false;  // false before the first reset()
  EgoChoice episode;
  mthrl::driving::BicycleState ego;
  mthrl::driving::BicycleCommand last_command;
  std::int64_t steps = 0;
  double time = 0;
  double traffic_time = 0;
  std::vector<ReplayTraffic::TrackState> tracks;
  std::vector<mthrl::VehicleState> others;  // the logged vehicles of the last step
};

// One framed state archive (rl::write_state).
void write_highd_state(const HighdState& state, std::ostream& out);
// Reads what write_highd_state wrote; nn::ArchiveError naming "highd env state" for a
// truncated, corrupt or malformed one.
HighdState read_highd_state(std::istream& in);

}  // namespace highd
