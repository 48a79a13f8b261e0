#pragma once
// Small synthetic highD recordings for the format tests: vehicles at constant velocity in given
// lanes of a 2+2 or 3+3 layout, completed by mthrl::highd::complete_recording.

#include <cmath>
#include <vector>

#include "mthrl/highd/derive.hpp"
#include "mthrl/highd/recording.hpp"

namespace mthrl::highd::testing {

struct Mover {
  int direction;  // 1 or 2
  int k;          // normalised lane (0 = next to the median)
  double x0, vx;  // image x of the centre at the first frame; signed image velocity
  int first_frame, frames;
  VehicleClass vehicle_class = VehicleClass::kCar;
};

// Markings for `lanes` lanes per direction: 4 m lanes from y = 8, a 2 m median.
inline Recording make_recording(int lanes, const std::vector<Mover>& movers, double duration = 20,
                                double section = 400) {
  Recording r;
  for (int i = 0; i <= lanes; ++i) r.meta.upper_lane_markings.push_back(8.0 + 4.0 * i);
  for (int i = 0; i <= lanes; ++i) r.meta.lower_lane_markings.push_back(10.0 + 4.0 * (lanes + i));
  r.meta.duration = duration;
  int id = 0;
  for (const Mover& m : movers) {
    TrackMeta t;
    t.id = ++id;
    t.width = m.vehicle_class == VehicleClass::kCar ? 4.5 : 15.0;
    t.height = m.vehicle_class == VehicleClass::kCar ? 2.0 : 2.5;
    t.vehicle_class = m.vehicle_class;
    t.driving_direction = m.direction;
    r.tracks.push_back(t);
    // Lane k's centre in image y: upper lanes count up from the median, lower lanes down.
    const std::vector<double>& mk =
        m.direction == 1 ? r.meta.upper_lane_markings : r.meta.lower_lane_markings;
    const std::size_t top = m.direction == 1 ? static_cast<std::size_t>(lanes - 1 - m.k)
                                             : static_cast<std::size_t>(m.k);
    const double cy = (mk[top] + mk[top + 1]) / 2;
    for (int f = 0; f < m.frames; ++f) {
      TrackRow row;
      row.frame = m.first_frame + f;
      row.id = t.id;
      row.width = t.width;
      row.height = t.height;
      row.x = m.x0 + m.vx * f / 25.0 - t.width / 2;
      row.y = cy - t.height / 2;
      row.x_velocity = m.vx;
      r.rows.push_back(row);
    }
  }
  complete_recording(r, 0, section);
  return r;
}

}  // namespace mthrl::highd::testing
