#include "init_csv.hpp"

#include <cmath>
#include <stdexcept>

#include "csv_table.hpp"

namespace highway {
namespace {

double finite(const CsvTable& t, std::size_t row, std::size_t column) {
  const double value = t.number(row, column);
  if (!std::isfinite(value)) t.fail(row, column, "expected a finite number");
  return value;
}

bool flag(const CsvTable& t, std::size_t row, std::size_t column) {
  const long long value = t.integer(row, column);
  if (value != 0 && value != 1) t.fail(row, column, "expected 0 or 1");
  return value == 1;
}

std::vector<Vehicle> vehicles_of(const CsvTable& t, const std::string& origin, const Road& road) {
  const std::size_t c_class = t.column("class"), c_x = t.column("x"), c_y = t.column("y");
  const std::size_t c_heading = t.column("heading"), c_speed = t.column("speed");
  const std::size_t c_target = t.column("target_speed"), c_delta = t.column("DELTA");
  const std::size_t c_timer = t.column("timer"), c_lane = t.column("lane_id");
  const std::size_t c_check = t.column("check_collisions");
  if (t.rows() == 0) throw std::runtime_error(origin + ": no vehicles");

  std::vector<Vehicle> vehicles;
  for (std::size_t row = 0; row < t.rows(); ++row) {
    Vehicle v;
    v.x = finite(t, row, c_x);
    v.y = finite(t, row, c_y);
    v.heading = finite(t, row, c_heading);
    v.speed = finite(t, row, c_speed);
    v.update_direction();
    const long long lane = t.integer(row, c_lane);
    if (lane < 0 || lane >= road.lane_count()) {
      t.fail(row, c_lane,
             "lane " + std::to_string(lane) + " is not on a road of " +
                 std::to_string(road.lane_count()) + " lanes");
    }
    v.lane = v.target_lane = static_cast<int>(lane);
    v.check_collisions = flag(t, row, c_check);
    const std::string& kind = t.field(row, c_class);
    if (kind == "IDMVehicle") {
      v.behaviour = Behaviour::kIdm;
      v.has_target_speed = true;
      v.target_speed = finite(t, row, c_target);
      v.delta = finite(t, row, c_delta);
      v.timer = finite(t, row, c_timer);
    } else if (kind != "Vehicle") {
      t.fail(row, c_class, "expected Vehicle or IDMVehicle, got '" + kind + "'");
    }
    vehicles.push_back(v);
  }
  return vehicles;
}

}  // namespace

std::vector<Vehicle> read_init_csv(const std::string& path, const Road& road) {
  return vehicles_of(CsvTable::read(path), path, road);
}

std::vector<Vehicle> parse_init_csv(const std::string& text, const std::string& origin,
                                    const Road& road) {
  return vehicles_of(CsvTable::parse(text, origin), origin, road);
}

}  // namespace highway
