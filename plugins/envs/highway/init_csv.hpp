#pragma once
// Reads a highway-env *_init.csv (every vehicle right after reset) into simulator vehicles.
//
// Columns: vehicle, class (Vehicle | IDMVehicle), x, y, heading, speed, target_speed, DELTA,
// timer, lane_id, check_collisions. The IDM-only columns are empty for a plain Vehicle. Rows are
// taken in file order, which is highway-env's list order (row 0 = the ego). A malformed value
// throws std::runtime_error naming the file, the line and the column.

#include <string>
#include <vector>

#include "road.hpp"
#include "vehicle.hpp"

namespace highway {

std::vector<Vehicle> read_init_csv(const std::string& path, const Road& road);
// The same from the file's text; `origin` names it in errors (the fuzz target's entry).
std::vector<Vehicle> parse_init_csv(const std::string& text, const std::string& origin,
                                    const Road& road);

}  // namespace highway
