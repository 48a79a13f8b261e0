#include "highd_state.hpp"

#include <utility>

#include "mthrl/rl/state_io.hpp"

namespace highd {
namespace {

using Table = mthrl::nn::MatrixR<double>;
constexpr const char* kSource = "highd env state";

// A VehicleState as a row of a table, and back.
constexpr int kVehicleColumns = 11;

void put(Table& t, Eigen::Index row, const mthrl::VehicleState& v) {
  t.row(row) << v.id, v.x, v.y, v.heading, v.speed, v.length, v.width, v.lane, v.crashed ? 1 : 0,
      v.acceleration, v.lateral_acceleration;
}

mthrl::VehicleState vehicle_of(const Table& t, Eigen::Index row) {
  mthrl::VehicleState v;
  v.id = static_cast<int>(t(row, 0));
  v.x = t(row, 1), v.y = t(row, 2), v.heading = t(row, 3), v.speed = t(row, 4);
  v.length = t(row, 5), v.width = t(row, 6);
  v.lane = static_cast<int>(t(row, 7));
  v.crashed = t(row, 8) != 0;
  v.acceleration = t(row, 9), v.lateral_acceleration = t(row, 10);
  return v;
}

// The stored form: the scalars in place; the tracks as a table of (reactive, target speed, the
// simulated vehicle) and the vehicles of the last step as another.
struct Stored {
  HighdState& s;
  Table tracks{0, 2 + kVehicleColumns};
  Table others{0, kVehicleColumns};

  void visit_state(mthrl::rl::StateVisitor& v) {
    v.flag("has_episode", s.has_episode);
    v.integer("episode/recording", s.episode.recording);
    v.integer("episode/track", s.episode.track);
    for (const auto& [name, value] : {std::pair{"ego/x", &s.ego.x},
                                      {"ego/y", &s.ego.y},
                                      {"ego/heading", &s.ego.heading},
                                      {"ego/speed", &s.ego.speed},
                                      {"last_command/acceleration", &s.last_command.acceleration},
                                      {"last_command/steering", &s.last_command.steering},
                                      {"time", &s.time},
                                      {"traffic/time", &s.traffic_time}}) {
      v.real(name, *value);
    }
    v.integer("steps", s.steps);
    v.table("traffic/tracks", tracks);
    v.table("others", others);
  }
};

}  // namespace

void write_highd_state(const HighdState& state, std::ostream& out) {
  HighdState copy = state;
  Stored stored{.s = copy};
  stored.tracks.resize(static_cast<Eigen::Index>(state.tracks.size()), 2 + kVehicleColumns);
  for (std::size_t i = 0; i < state.tracks.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    stored.tracks(r, 0) = state.tracks[i].reactive ? 1 : 0;
    stored.tracks(r, 1) = state.tracks[i].target_speed;
    Table vehicle(1, kVehicleColumns);
    put(vehicle, 0, state.tracks[i].simulated);
    stored.tracks.block(r, 2, 1, kVehicleColumns) = vehicle;
  }
  stored.others.resize(static_cast<Eigen::Index>(state.others.size()), kVehicleColumns);
  for (std::size_t i = 0; i < state.others.size(); ++i) {
    put(stored.others, static_cast<Eigen::Index>(i), state.others[i]);
  }
  mthrl::rl::write_state(stored, out);
}

HighdState read_highd_state(std::istream& in) {
  HighdState state;
  Stored stored{.s = state};
  mthrl::rl::read_state(stored, in, kSource);
  for (Eigen::Index r = 0; r < stored.tracks.rows(); ++r) {
    const double reactive = stored.tracks(r, 0);
    if (reactive != 0 && reactive != 1) {
      throw mthrl::nn::ArchiveError(kSource, "a track's reactive flag is not 0 or 1");
    }
    const Table vehicle = stored.tracks.block(r, 2, 1, kVehicleColumns);
    state.tracks.push_back({.reactive = reactive == 1,
                            .simulated = vehicle_of(vehicle, 0),
                            .target_speed = stored.tracks(r, 1)});
  }
  for (Eigen::Index r = 0; r < stored.others.rows(); ++r) {
    state.others.push_back(vehicle_of(stored.others, r));
  }
  return state;
}

}  // namespace highd
