#pragma once
// The DrivingScene of a highD episode: the straight lanes of the ego's direction (lane k along +x
// from x = 0 to the section's length, centreline y = lane_centre(k)), the ego (index 0) and the
// logged vehicles present, with neighbours, lanes and collisions recomputed from geometry (the
// recorded *Id columns describe the logged ego, not the agent). The rules are the highway env's:
// a vehicle is on a lane within 1 m of its edges; the front neighbour is the nearest with s >= the
// ego's, the rear the nearest with s < it; TTC is bumper gap / closing speed along the lane; the
// ego is off road when its centre leaves the carriageway, crashed from the step its rectangle
// first overlaps another's.

#include <vector>

#include "mthrl/highd/geometry.hpp"
#include "mthrl/scene.hpp"

namespace highd {

class ReplayScene final : public mthrl::DrivingScene {
 public:
  // A scene on `frame` (which must outlive it); `speed_limit` for every lane [m/s].
  void reset(const mthrl::highd::DirectionFrame* frame, double speed_limit);
  // The ego's state and the logged vehicles; sets lanes and the collision flag. `time` [s].
  void update(const mthrl::VehicleState& ego, const std::vector<mthrl::VehicleState>& others,
              double time);

  int lane_count() const override { return frame_->lane_count(); }
  double lane_width(int lane) const override;
  double speed_limit(int lane) const override;
  mthrl::Frenet to_frenet(int lane, double x, double y) const override;
  void from_frenet(int lane, mthrl::Frenet f, double* x, double* y) const override;
  double lane_heading(int lane, double s) const override;

  const mthrl::VehicleState& ego() const override { return vehicles_.front(); }
  std::span<const mthrl::VehicleState> vehicles() const override { return vehicles_; }
  std::optional<mthrl::VehicleState> neighbour(int lane, mthrl::Side side) const override;
  double ego_centre_offset() const override;
  double ttc_to_leader(int lane, double cap) const override;
  mthrl::Violation violation() const override;
  mthrl::VehicleState predict(int index, double dt) const override;
  double time() const override { return time_; }

 private:
  void check(int lane) const;  // std::out_of_range for a lane that does not exist
  // Index of the neighbour (into vehicles_), -1 for none.
  int neighbour_index(int lane, mthrl::Side side) const;

  const mthrl::highd::DirectionFrame* frame_ = nullptr;
  double speed_limit_ = 0;
  std::vector<mthrl::VehicleState> vehicles_{1};
  double time_ = 0;
};

// Whether two vehicles' rectangles (centre, heading, length, width) overlap: the separating-axis
// test on their four edge normals.
bool rectangles_overlap(const mthrl::VehicleState& a, const mthrl::VehicleState& b);

}  // namespace highd
