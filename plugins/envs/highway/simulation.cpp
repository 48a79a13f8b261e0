#include "simulation.hpp"

#include <utility>

namespace highway {

void place_vehicle(const Road& road, Vehicle* v) {
  v->lane = road.closest_lane(v->x, v->y, v->heading);
  v->target_lane = v->lane;
  v->update_direction();
}

Simulation::Simulation(Road road, SimulationParams params)
    : road_(std::move(road)), params_(params) {}

void Simulation::reset(std::vector<Vehicle> vehicles) {
  vehicles_ = std::move(vehicles);
  occupancy_.rebuild(road_, vehicles_);
}

void Simulation::step_vehicle(Vehicle& v, double dt) const {
  if (v.is_idm()) v.timer += dt;
  v.applied = v.command;
  mthrl::driving::clip_command(params_.bicycle, v.speed, v.crashed, &v.applied);
  if (v.clip_persists) v.command = v.applied;
  mthrl::driving::BicycleState state{v.x, v.y, v.heading, v.speed};
  mthrl::driving::bicycle_step(params_.bicycle, v.applied, dt, &state);
  v.x = state.x;
  v.y = state.y;
  // A predicted impact moves the vehicle after its own motion and marks it crashed.
  if (v.impact_pending) {
    v.x += v.impact_x;
    v.y += v.impact_y;
    v.crashed = true;
    v.impact_pending = false;
  }
  v.heading = state.heading;
  v.speed = state.speed;
  v.lane = road_.closest_lane(v.x, v.y, v.heading);
  v.update_direction();
}

void Simulation::frame(double dt) {
  // Act: IDM vehicles decide in list order; later ones see earlier target-lane changes.
  changing_lane_.clear();
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    const Vehicle& v = vehicles_[i];
    if (v.is_idm() && v.lane != v.target_lane) changing_lane_.push_back(static_cast<int>(i));
  }
  TrafficContext context{params_.traffic, road_, vehicles_, occupancy_, changing_lane_};
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    if (vehicles_[i].is_idm()) act_idm(context, static_cast<int>(i));
  }
  // Integrate, then refresh the lane index and handle collisions on the new state.
  for (Vehicle& v : vehicles_) step_vehicle(v, dt);
  occupancy_.rebuild(road_, vehicles_);
  collisions_.handle(vehicles_, dt, params_.brute_force);
}

}  // namespace highway
