#include "env_state.hpp"

#include <fmt/format.h>

#include <cmath>
#include <type_traits>

#include "mthrl/rl/state_io.hpp"

namespace highway {
namespace {

constexpr const char* kSource = "highway env state";
using Table = mthrl::nn::MatrixR<double>;

int field_count() {
  int count = 0;
  Vehicle v;
  Vehicle::for_each_field(v, [&](const char*, const auto&) { ++count; });
  return count;
}

// The stored value of a field of type F, checked to be one F can hold exactly.
template <class F>
F field_value(double stored, int vehicle, const char* name, int lanes) {
  const auto fail = [&](const char* why) {
    throw mthrl::nn::ArchiveError(
        kSource, fmt::format("vehicle {} field '{}' = {} {}", vehicle, name, stored, why));
  };
  if constexpr (std::is_same_v<F, double>) {
    return stored;
  } else {
    if (stored != std::floor(stored)) fail("is not an integer");
    if constexpr (std::is_same_v<F, bool>) {
      if (stored != 0 && stored != 1) fail("is not 0 or 1");
      return stored == 1;
    } else if constexpr (std::is_same_v<F, Behaviour>) {
      if (stored != 0 && stored != 1) fail("is not a behaviour (0 plain, 1 IDM)");
      return static_cast<Behaviour>(static_cast<int>(stored));
    } else {
      // Every int field of a Vehicle is a lane index (lane, target_lane).
      static_assert(std::is_same_v<F, int>, "a Vehicle field of a type env_state cannot store");
      if (stored < 0 || stored >= lanes)
        fail(fmt::format("is off the {}-lane road", lanes).c_str());
      return static_cast<int>(stored);
    }
  }
}

// The stored form of an EnvState: its vehicles as a table, one row per vehicle and one column
// per Vehicle field (Vehicle::for_each_field's order), and its other fields in place.
struct StoredState {
  int lanes;
  Table vehicles;
  EnvState& state;

  void visit_state(mthrl::rl::StateVisitor& v) {
    v.constant("highway/lanes", lanes);
    v.table("highway/vehicle_table", vehicles);
    v.real("highway/time", state.time);
    v.integer("highway/frames", state.frames);
    v.integer("highway/steps", state.steps);
    v.real("highway/last_command/acceleration", state.last_command.acceleration);
    v.real("highway/last_command/steering", state.last_command.steering);
  }
};

Table vehicle_table(const std::vector<Vehicle>& vehicles) {
  Table table(static_cast<Eigen::Index>(vehicles.size()), field_count());
  for (Eigen::Index i = 0; i < table.rows(); ++i) {
    int column = 0;
    Vehicle::for_each_field(
        vehicles[static_cast<std::size_t>(i)],
        [&](const char*, const auto& field) { table(i, column++) = static_cast<double>(field); });
  }
  return table;
}

std::vector<Vehicle> vehicles_of(const Table& table, int lanes) {
  if (table.rows() < 1) {
    throw mthrl::nn::ArchiveError(kSource, "the state holds no vehicle (the ego is missing)");
  }
  std::vector<Vehicle> vehicles(static_cast<std::size_t>(table.rows()));
  for (Eigen::Index i = 0; i < table.rows(); ++i) {
    int column = 0;
    Vehicle::for_each_field(
        vehicles[static_cast<std::size_t>(i)], [&](const char* name, auto& field) {
          using F = std::remove_reference_t<decltype(field)>;
          field = field_value<F>(table(i, column++), static_cast<int>(i), name, lanes);
        });
  }
  return vehicles;
}

}  // namespace

void write_env_state(const EnvState& state, int lanes, std::ostream& out) {
  // The saver only reads the fields it is given.
  mthrl::rl::write_state(
      StoredState{lanes, vehicle_table(state.vehicles), const_cast<EnvState&>(state)}, out);
}

EnvState read_env_state(std::istream& in, int lanes) {
  EnvState state;
  StoredState stored{lanes, Table(0, field_count()), state};
  mthrl::rl::read_state(stored, in, kSource);
  state.vehicles = vehicles_of(stored.vehicles, lanes);
  return state;
}

}  // namespace highway
