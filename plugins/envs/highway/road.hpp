#pragma once
// Road geometry: straight lanes with highway-env's Frenet coordinates, on-lane tests and the
// closest-lane rule. A road is a list of parallel lanes numbered from 0 (lowest y).

#include <vector>

namespace highway {

// Frenet coordinates on one lane: s along it from its start, r to its left (+y for our roads).
struct LanePoint {
  double s = 0;
  double r = 0;
};

// highway-env's StraightLane between two points.
class StraightLane {
 public:
  StraightLane(double x0, double y0, double x1, double y1, double width, double speed_limit);

  LanePoint local(double x, double y) const;
  void position(double s, double r, double* x, double* y) const;
  double heading() const { return heading_; }
  double length() const { return length_; }
  double width() const { return width_; }
  double speed_limit() const { return speed_limit_; }

  // |r| <= width/2 + margin and -5 <= s < length + 5 (5 m = a vehicle length).
  bool on_lane(LanePoint p, double margin) const;
  // A lane change may target this lane: |r| <= 2 width and 0 <= s < length + 5.
  bool reachable_from(LanePoint p) const;
  // |r| + distance beyond the ends + 1.0 |wrap(heading - lane heading)|.
  double distance_with_heading(LanePoint p, double heading) const;

 private:
  double x0_, y0_;
  double dir_x_, dir_y_;  // unit direction; lateral is (-dir_y, dir_x)
  double heading_, length_, width_, speed_limit_;
};

class Road {
 public:
  // `lanes` lanes from (0, i width) to (length, i width), as highway-env's straight_road_network.
  Road(int lanes, double lane_width, double length, double speed_limit);

  int lane_count() const { return static_cast<int>(lanes_.size()); }
  const StraightLane& lane(int id) const { return lanes_[static_cast<std::size_t>(id)]; }
  // Lane minimising distance_with_heading; the first lane wins ties.
  int closest_lane(double x, double y, double heading) const;
  // highway-env's on_road: on the closest lane with margin 0.
  bool on_road(int lane, double x, double y) const;

 private:
  std::vector<StraightLane> lanes_;
};

}  // namespace highway
