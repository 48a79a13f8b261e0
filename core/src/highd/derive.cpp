#include "mthrl/highd/derive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mthrl/highd/geometry.hpp"

namespace mthrl::highd {
namespace {

struct Placed {
  std::size_t row;
  int lane;       // laneId
  double ahead;   // centre along the direction of travel
  double length;  // box extent along x
  int direction;
};

// laneId of image y for `direction`: the lane whose markings contain y (the nearest outside).
int lane_id_at(const RecordingMeta& meta, int direction, double y) {
  const std::vector<double>& m =
      direction == 1 ? meta.upper_lane_markings : meta.lower_lane_markings;
  std::size_t j = 0;  // image order, from the top
  while (j + 2 < m.size() && y >= m[j + 1]) ++j;
  const int upper = static_cast<int>(meta.upper_lane_markings.size());
  return direction == 1 ? static_cast<int>(j) + 2 : upper + 2 + static_cast<int>(j);
}

// Ids of the vehicles around `self` in lane `lane` among `frame` (same direction).
struct Around {
  int preceding = 0, alongside = 0, following = 0;
};
Around around(const std::vector<Placed>& frame, const Recording& r, const Placed& self, int lane) {
  Around out;
  double best_ahead = std::numeric_limits<double>::infinity(), best_behind = best_ahead;
  double best_along = best_ahead;
  for (const Placed& o : frame) {
    if (o.row == self.row || o.lane != lane || o.direction != self.direction) continue;
    const double d = o.ahead - self.ahead;
    const int id = r.rows[o.row].id;
    const bool overlaps = lane != self.lane && std::abs(d) < (o.length + self.length) / 2;
    if (overlaps) {
      if (std::abs(d) < best_along) best_along = std::abs(d), out.alongside = id;
    } else if (d > 0 || (d == 0 && o.row > self.row)) {
      if (d < best_ahead) best_ahead = d, out.preceding = id;
    } else if (-d < best_behind) {
      best_behind = -d, out.following = id;
    }
  }
  return out;
}

void complete_rows(Recording& r, double x_low, double x_high) {
  int last_frame = 0;
  for (const TrackRow& row : r.rows) last_frame = std::max(last_frame, row.frame);
  std::vector<std::vector<Placed>> frames(static_cast<std::size_t>(last_frame) + 1);
  for (std::size_t k = 0; k < r.tracks.size(); ++k) {
    const TrackMeta& t = r.tracks[k];
    const double sign = t.driving_direction == 1 ? -1.0 : 1.0;
    for (std::size_t i = r.first_row[k];
         i < r.first_row[k] + static_cast<std::size_t>(t.num_frames); ++i) {
      TrackRow& row = r.rows[i];
      const double cx = row.x + row.width / 2, cy = row.y + row.height / 2;
      row.lane_id = lane_id_at(r.meta, t.driving_direction, cy);
      row.front_sight_distance = sign > 0 ? x_high - cx : cx - x_low;
      row.back_sight_distance = sign > 0 ? cx - x_low : x_high - cx;
      frames[static_cast<std::size_t>(row.frame)].push_back(
          {i, row.lane_id, sign * cx, row.width, t.driving_direction});
    }
  }
  for (const std::vector<Placed>& frame : frames) {
    for (const Placed& self : frame) {
      TrackRow& row = r.rows[self.row];
      // Left is towards the median: laneId + 1 for direction 1, - 1 for direction 2.
      const int left = self.direction == 1 ? self.lane + 1 : self.lane - 1;
      const int right = self.direction == 1 ? self.lane - 1 : self.lane + 1;
      const Around same = around(frame, r, self, self.lane);
      row.preceding_id = same.preceding, row.following_id = same.following;
      Around l, rt;
      if (lane_index(r.meta, self.direction, left) >= 0) l = around(frame, r, self, left);
      if (lane_index(r.meta, self.direction, right) >= 0) rt = around(frame, r, self, right);
      row.left_preceding_id = l.preceding, row.left_alongside_id = l.alongside;
      row.left_following_id = l.following;
      row.right_preceding_id = rt.preceding, row.right_alongside_id = rt.alongside;
      row.right_following_id = rt.following;
      row.dhw = row.thw = row.ttc = row.preceding_x_velocity = 0;
      if (same.preceding == 0) continue;
      const TrackMeta& pm = r.tracks[static_cast<std::size_t>(same.preceding - 1)];
      const TrackRow& p = r.rows[r.first_row[static_cast<std::size_t>(pm.id - 1)] +
                                 static_cast<std::size_t>(row.frame - pm.initial_frame)];
      const double sign = self.direction == 1 ? -1.0 : 1.0;
      const double gap =
          sign * ((p.x + p.width / 2) - (row.x + row.width / 2)) - (p.width + row.width) / 2;
      row.dhw = std::max(0.0, gap);
      row.preceding_x_velocity = p.x_velocity;
      const double speed = std::abs(row.x_velocity), closing = speed - std::abs(p.x_velocity);
      if (speed > 0) row.thw = row.dhw / speed;
      if (closing > 0) row.ttc = row.dhw / closing;
    }
  }
}

// The smallest positive value of a column over a track's rows, -1 when none.
template <class Get>
double min_positive(std::span<const TrackRow> rows, Get get) {
  double best = -1;
  for (const TrackRow& row : rows) {
    const double v = get(row);
    if (v > 0 && (best < 0 || v < best)) best = v;
  }
  return best;
}

}  // namespace

void complete_recording(Recording& r, double x_low, double x_high) {
  r.first_row.clear();
  for (std::size_t k = 0, i = 0; k < r.tracks.size(); ++k) {
    TrackMeta& t = r.tracks[k];
    r.first_row.push_back(i);
    const std::size_t begin = i;
    while (i < r.rows.size() && r.rows[i].id == t.id) ++i;
    t.initial_frame = r.rows[begin].frame;
    t.final_frame = r.rows[i - 1].frame;
    t.num_frames = static_cast<int>(i - begin);
  }
  complete_rows(r, x_low, x_high);
  RecordingMeta& m = r.meta;
  m.num_vehicles = static_cast<int>(r.tracks.size());
  m.num_cars = m.num_trucks = 0;
  m.total_driven_distance = m.total_driven_time = 0;
  for (std::size_t k = 0; k < r.tracks.size(); ++k) {
    TrackMeta& t = r.tracks[k];
    const std::span<const TrackRow> rows = r.rows_of(k);
    t.traveled_distance = std::abs((rows.back().x + rows.back().width / 2) -
                                   (rows.front().x + rows.front().width / 2));
    t.min_x_velocity = std::numeric_limits<double>::infinity();
    t.max_x_velocity = 0;
    double sum = 0;
    t.num_lane_changes = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double v = std::abs(rows[i].x_velocity);
      t.min_x_velocity = std::min(t.min_x_velocity, v);
      t.max_x_velocity = std::max(t.max_x_velocity, v);
      sum += v;
      if (i > 0 && rows[i].lane_id != rows[i - 1].lane_id) ++t.num_lane_changes;
    }
    t.mean_x_velocity = sum / static_cast<double>(rows.size());
    t.min_dhw = min_positive(rows, [](const TrackRow& row) { return row.dhw; });
    t.min_thw = min_positive(rows, [](const TrackRow& row) { return row.thw; });
    t.min_ttc = min_positive(rows, [](const TrackRow& row) { return row.ttc; });
    (t.vehicle_class == VehicleClass::kCar ? m.num_cars : m.num_trucks) += 1;
    m.total_driven_distance += t.traveled_distance;
    m.total_driven_time += (t.num_frames - 1) / static_cast<double>(m.frame_rate);
  }
}

}  // namespace mthrl::highd
