#pragma once
// Who is on which lane, sorted by Frenet s: the neighbour search of highway-env's
// Road.neighbour_vehicles without its O(N) scan per query.
//
// A vehicle belongs to a lane when it is on it with a 1 m margin (|r| <= w/2 + 1, -5 <= s <
// length + 5), so a vehicle between two lanes is in both. Each lane keeps its members sorted by
// (s, index), maintained by insertion sort of the previous frame's order (O(N) when vehicles
// rarely overtake). Queries reproduce highway-env's tie-breaking exactly:
//   front = the smallest s_v >= s, the LAST vehicle in list order among equal s;
//   rear  = the largest s_v < s, the FIRST vehicle in list order among equal s.

#include <span>
#include <vector>

#include "road.hpp"
#include "vehicle.hpp"

namespace highway {

struct Neighbours {
  int front = -1;  // vehicle index, -1 when none
  int rear = -1;
};

class LaneOccupancy {
 public:
  // Recomputes every vehicle's coordinates on every lane and the sorted members of each lane.
  void rebuild(const Road& road, std::span<const Vehicle> vehicles);

  // Coordinates of vehicle `index` on `lane`, as of the last rebuild.
  const LanePoint& local(int lane, int index) const {
    return local_[static_cast<std::size_t>(lane) * count_ + static_cast<std::size_t>(index)];
  }
  // The neighbours of vehicle `self` on `lane` (self need not be on that lane).
  Neighbours around(int lane, int self) const;
  // The neighbours of a point at coordinate s on `lane`, excluding vehicle `self` (-1: nobody).
  Neighbours around_s(int lane, double s, int self) const;
  // highway-env's own O(N) scan over all vehicles in list order: the same answers, kept as the
  // quadratic baseline of the benchmark and as the oracle of the tie-breaking tests.
  Neighbours around_s_by_scan(int lane, double s, int self) const;
  // Makes around()/around_s() use the scan.
  void set_brute_force(bool on) { brute_force_ = on; }

 private:
  struct Entry {
    double s;
    int index;
  };
  std::size_t count_ = 0;
  std::vector<LanePoint> local_;             // lane-major: [lane * count + index]
  std::vector<std::vector<int>> order_;      // per lane: every vehicle, sorted by (s, index)
  std::vector<std::vector<Entry>> members_;  // per lane: vehicles on the lane, sorted
  std::vector<char> on_lane_;                // lane-major, like local_
  bool brute_force_ = false;
};

}  // namespace highway
