#pragma once
// The traffic simulation of highway-env's Road: one frame = every vehicle acts (sequentially, in
// list order), then every vehicle integrates dt, then collisions are handled. Vehicle 0 is the ego
// by convention; it is driven by whoever sets its command.

#include <span>
#include <vector>

#include "collisions.hpp"
#include "idm_mobil.hpp"
#include "lane_occupancy.hpp"
#include "mthrl/driving/bicycle.hpp"
#include "road.hpp"
#include "vehicle.hpp"

namespace highway {

struct SimulationParams {
  TrafficParams traffic;
  mthrl::driving::BicycleParams bicycle;  // length 5, speed limits +-40
  // Benchmark baseline only: highway-env's O(N^2) neighbour scan and pair loop.
  bool brute_force = false;
};

class Simulation {
 public:
  Simulation(Road road, SimulationParams params);

  // Replaces every vehicle. Their lane fields must be set (see place_vehicle).
  void reset(std::vector<Vehicle> vehicles);
  // One frame of dt seconds.
  void frame(double dt);

  const Road& road() const { return road_; }
  std::span<const Vehicle> vehicles() const { return vehicles_; }
  Vehicle& vehicle(int index) { return vehicles_[static_cast<std::size_t>(index)]; }
  const Vehicle& vehicle(int index) const { return vehicles_[static_cast<std::size_t>(index)]; }
  const LaneOccupancy& occupancy() const { return occupancy_; }
  const SimulationParams& params() const { return params_; }

 private:
  void step_vehicle(Vehicle& v, double dt) const;

  Road road_;
  SimulationParams params_;
  std::vector<Vehicle> vehicles_;
  LaneOccupancy occupancy_;
  CollisionDetector collisions_;
  std::vector<int> changing_lane_;
};

// Initialises a vehicle at a pose the way highway-env's constructors do: closest lane from the
// pose, target lane = that lane, direction cache filled.
void place_vehicle(const Road& road, Vehicle* v);

}  // namespace highway
