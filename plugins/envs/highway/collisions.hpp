#pragma once
// Vehicle-vehicle collisions as highway-env's Road.step does them: for every pair i < j in list
// order where at least one checks collisions, a circle pre-check, then the separating-axis test
// on the two rectangles. A predicted contact over the next dt sets opposite impacts (half the
// minimum translation each, applied at the next step); a current overlap crashes both.
//
// Pairs that fail the pre-check have no effect, so a sweep over vehicles sorted by x finds the
// few candidate pairs in O(N) (nearly sorted order is kept between frames); they are then handled
// in (i, j) order, so a later pair overwrites an earlier impact exactly as in highway-env.

#include <span>
#include <vector>

#include "vehicle.hpp"

namespace highway {

// The separating-axis result for rectangles A and B (utils.are_polygons_intersecting).
struct SatResult {
  bool intersecting = false;
  bool will_intersect = false;
  double translation_x = 0, translation_y = 0;  // valid when will_intersect
};

// SAT of A against B, with A's projection extended by its motion relative to B over dt.
SatResult separating_axis_test(const Vehicle& a, const Vehicle& b, double dt);

class CollisionDetector {
 public:
  // Handles every pair of the current (post-step) state. `brute_force` checks all N^2/2 pairs
  // instead of sweeping: same result, kept as the quadratic baseline of the benchmark.
  void handle(std::span<Vehicle> vehicles, double dt, bool brute_force = false);

 private:
  void handle_pair(Vehicle& a, Vehicle& b, double dt) const;

  std::vector<int> order_;  // vehicle indices sorted by x
  std::vector<std::pair<int, int>> candidates_;
};

}  // namespace highway
