#pragma once
// The DrivingScene queries over the simulator: lane geometry and Frenet coordinates, neighbours
// (highway-env's rule: nearest by s among vehicles within 1 m of the lane's edges), TTC to the
// leader, the violation flag, and constant-velocity prediction. Vehicle 0 is the ego.

#include <vector>

#include "mthrl/scene.hpp"
#include "simulation.hpp"

namespace highway {

class HighwayScene final : public mthrl::DrivingScene {
 public:
  explicit HighwayScene(const Simulation& sim) : sim_(sim) {}

  // Copies the simulator's vehicles into the VehicleState list; call after every change.
  void refresh(double time);

  int lane_count() const override { return sim_.road().lane_count(); }
  double lane_width(int lane) const override { return checked(lane).width(); }
  double speed_limit(int lane) const override { return checked(lane).speed_limit(); }
  mthrl::Frenet to_frenet(int lane, double x, double y) const override;
  void from_frenet(int lane, mthrl::Frenet f, double* x, double* y) const override;
  double lane_heading(int lane, double s) const override;

  const mthrl::VehicleState& ego() const override { return states_.front(); }
  std::span<const mthrl::VehicleState> vehicles() const override { return states_; }
  std::optional<mthrl::VehicleState> neighbour(int lane, mthrl::Side side) const override;
  double ego_centre_offset() const override;
  double ttc_to_leader(int lane, double cap) const override;
  mthrl::Violation violation() const override;
  mthrl::VehicleState predict(int index, double dt) const override;
  double time() const override { return time_; }

 private:
  // The lane, or std::out_of_range naming the bad id.
  const StraightLane& checked(int lane) const;

  const Simulation& sim_;
  std::vector<mthrl::VehicleState> states_;
  double time_ = 0;
};

}  // namespace highway
