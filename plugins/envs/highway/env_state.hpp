#pragma once
// The saved state of a HighwayEnvironment (its Env::save_state/load_state): every vehicle's
// fields, the policy clock, the step count and the last command. The env's random stream is not
// in it: only reset(seed) draws from it, and reseeds it first. Everything else the simulation
// keeps (lane occupancy, the collision sweep order) is rebuilt from the vehicles, and comes out
// the same because both orders are total (position, then index).

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "mthrl/driving/bicycle.hpp"
#include "vehicle.hpp"

namespace highway {

struct EnvState {
  std::vector<Vehicle> vehicles;
  double time = 0;          // the policy clock's simulated time [s]
  std::int64_t frames = 0;  // simulation frames since reset
  std::int64_t steps = 0;   // env steps since reset
  mthrl::driving::BicycleCommand last_command;
};

// Writes `state` as one framed state archive (rl::write_state); `lanes` records its road.
void write_env_state(const EnvState& state, int lanes, std::ostream& out);

// Reads what write_env_state wrote, into a new EnvState: the env it belongs to changes only once
// this returns. Throws nn::ArchiveError, naming "highway env state" and the problem, for a
// truncated or corrupt stream, a state of a road with another lane count, another build's
// vehicle fields, or a field value the simulation cannot hold (a lane off the road, a flag other
// than 0/1).
EnvState read_env_state(std::istream& in, int lanes);

}  // namespace highway
