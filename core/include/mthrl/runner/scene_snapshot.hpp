#pragma once
// SceneSnapshot: what a guidance needs to build at a past state, kept with a replay row.
//
// The low-level critic target at a high-level termination (Eq. 7 and 15) uses the guidance that
// the high-level target policy picks at s', built when the target is computed, long after the
// env has moved on. Guidance::build_into() and action_space_into() read only the ego and the
// road geometry around it, so a snapshot holds those: the ego's state, and for every lane its
// Frenet coordinates, heading, width and speed limit at the ego. Each lane is taken as the
// straight line through the ego's foot point with that heading, which is exact on straight roads
// (highway-env's, highD's) and a local linearisation on curved ones. A snapshot has no other
// vehicles: neighbour() is empty, ttc_to_leader() gives the cap and violation() is clear.
//
// It is a fixed-size value (no allocation), so a ring of snapshots beside the replay costs
// nothing per step but the copy.

#include <array>
#include <span>

#include "mthrl/export.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::runner {

class MTHRL_API SceneSnapshot : public DrivingScene {
 public:
  static constexpr int kMaxLanes = 16;

  SceneSnapshot() = default;
  // Captures `scene`. Throws std::invalid_argument for more than kMaxLanes lanes.
  explicit SceneSnapshot(const DrivingScene& scene) { capture(scene); }
  void capture(const DrivingScene& scene);

  // The snapshot as kValues plain numbers (for a checkpoint, runner/checkpoint.hpp), and back.
  // restore() throws std::invalid_argument for values no capture() could have produced (a lane
  // count out of range, a non-integral id or lane), and then leaves the snapshot as it was.
  static constexpr int kValues = 13 + 5 * kMaxLanes;
  void store(std::span<double, kValues> out) const;
  void restore(std::span<const double, kValues> values);

  int lane_count() const override { return lane_count_; }
  double lane_width(int lane) const override { return lanes_[index(lane)].width; }
  double speed_limit(int lane) const override { return lanes_[index(lane)].speed_limit; }
  Frenet to_frenet(int lane, double x, double y) const override;
  void from_frenet(int lane, Frenet f, double* x, double* y) const override;
  double lane_heading(int lane, double) const override { return lanes_[index(lane)].heading; }

  const VehicleState& ego() const override { return ego_; }
  std::span<const VehicleState> vehicles() const override { return {&ego_, 1}; }
  std::optional<VehicleState> neighbour(int, Side) const override { return std::nullopt; }
  double ego_centre_offset() const override;
  double ttc_to_leader(int, double cap) const override { return cap; }
  Violation violation() const override { return {}; }
  VehicleState predict(int index, double dt) const override;
  double time() const override { return time_; }

 private:
  // Lane `lane` at the ego: the Frenet coordinates of the ego on it, and its direction there.
  struct LaneAtEgo {
    double s = 0, r = 0;
    double heading = 0;
    double width = 0, speed_limit = 0;
  };
  std::size_t index(int lane) const;

  VehicleState ego_;
  double time_ = 0;
  int lane_count_ = 0;
  std::array<LaneAtEgo, kMaxLanes> lanes_{};
};

}  // namespace mthrl::runner
