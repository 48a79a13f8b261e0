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

}  // namespace

void write_env_state(const EnvState& state, int lanes, std::ostream& out) {
  const auto count = static_cast<Eigen::Index>(state.vehicles.size());
  Table table(count, field_count());
  for (Eigen::Index i = 0; i < count; ++i) {
    int column = 0;
    Vehicle::for_each_field(
        state.vehicles[static_cast<std::size_t>(i)],
        [&](const char*, const auto& field) { table(i, column++) = static_cast<double>(field); });
  }
  mthrl::rl::StateWriter w;
  w.add_int("highway/lanes", lanes);
  w.add_int("highway/fields", table.cols());
  w.add_int("highway/vehicles", count);
  w.archive().add_matrix<double>("highway/vehicle_table", table);
  w.add_real("highway/time", state.time);
  w.add_int("highway/frames", state.frames);
  w.add_int("highway/steps", state.steps);
  w.add_real("highway/last_command/acceleration", state.last_command.acceleration);
  w.add_real("highway/last_command/steering", state.last_command.steering);
  w.write(out);
}

EnvState read_env_state(std::istream& in, int lanes) {
  const mthrl::rl::StateReader r = mthrl::rl::StateReader::read(in, kSource);
  const std::int64_t saved_lanes = r.read_int("highway/lanes");
  if (saved_lanes != lanes) {
    throw mthrl::nn::ArchiveError(
        kSource,
        fmt::format("the state is of a {}-lane road, this env has {} lanes", saved_lanes, lanes));
  }
  const std::int64_t fields = r.read_int("highway/fields");
  if (fields != field_count()) {
    throw mthrl::nn::ArchiveError(
        kSource, fmt::format("the state holds {} fields per vehicle, this build has {}", fields,
                             field_count()));
  }
  const std::int64_t count = r.read_int("highway/vehicles");
  if (count < 1) {
    throw mthrl::nn::ArchiveError(kSource, fmt::format("the state holds {} vehicles", count));
  }
  Table table(count, fields);
  r.archive().read_matrix<double>("highway/vehicle_table", table);

  EnvState state;
  state.vehicles.resize(static_cast<std::size_t>(count));
  for (Eigen::Index i = 0; i < count; ++i) {
    int column = 0;
    Vehicle::for_each_field(
        state.vehicles[static_cast<std::size_t>(i)], [&](const char* name, auto& field) {
          using F = std::remove_reference_t<decltype(field)>;
          field = field_value<F>(table(i, column++), static_cast<int>(i), name, lanes);
        });
  }
  state.time = r.read_real("highway/time");
  state.frames = r.read_int("highway/frames");
  state.steps = r.read_int("highway/steps");
  state.last_command.acceleration = r.read_real("highway/last_command/acceleration");
  state.last_command.steering = r.read_real("highway/last_command/steering");
  return state;
}

}  // namespace highway
