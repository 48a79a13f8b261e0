#pragma once
// StraightRoadScene: a DrivingScene of parallel straight lanes along +x, lane i centred at
// y = i * width, with vehicles placed by hand. It lets guidance and safety code be tested without
// an environment plugin; its geometry matches highway-env's straight road.
//
//   mthrl::testing::StraightRoadScene scene(3, 4.0);
//   scene.ego_state() = {.id = 0, .x = 0, .y = 4, .speed = 25, .lane = 1};

#include <vector>

#include "mthrl/scene.hpp"

namespace mthrl::testing {

class StraightRoadScene : public DrivingScene {
 public:
  StraightRoadScene(int lanes, double width, double speed_limit = 30.0);
  ~StraightRoadScene() override;

  // Mutable state: the ego is vehicles_[0]; lane fields are refreshed by refresh_lanes().
  VehicleState& ego_state() { return vehicles_[0]; }
  void add_vehicle(const VehicleState& v) { vehicles_.push_back(v); }
  // Vehicle `index` of vehicles() (0 is the ego), to move it between steps.
  VehicleState& vehicle_state(int index) { return vehicles_.at(index); }
  void set_time(double t) { time_ = t; }
  // Sets every vehicle's lane to the lane closest to its y.
  void refresh_lanes();

  int lane_count() const override { return lanes_; }
  double lane_width(int) const override { return width_; }
  double speed_limit(int) const override { return speed_limit_; }
  Frenet to_frenet(int lane, double x, double y) const override;
  void from_frenet(int lane, Frenet f, double* x, double* y) const override;
  double lane_heading(int, double) const override { return 0.0; }

  const VehicleState& ego() const override { return vehicles_[0]; }
  std::span<const VehicleState> vehicles() const override { return vehicles_; }
  std::optional<VehicleState> neighbour(int lane, Side side) const override;
  double ego_centre_offset() const override;
  double ttc_to_leader(int lane, double cap) const override;
  Violation violation() const override;
  VehicleState predict(int index, double dt) const override;
  double time() const override { return time_; }

 private:
  int lanes_;
  double width_;
  double speed_limit_;
  double time_ = 0;
  std::vector<VehicleState> vehicles_;
};

}  // namespace mthrl::testing
