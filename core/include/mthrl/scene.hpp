#pragma once
// DrivingScene: the read-only queries on a driving environment that the runner, the guidance
// plugins, the safety module and the metrics need. An Env that simulates or replays road traffic
// exposes one (Env::scene()); code that consumes it never includes an environment plugin.
//
// Conventions (shared with highway-env and highD after conversion):
//   - world frame: x along the road, y grows with the lane index, heading atan2-style (positive
//     turns towards +y, i.e. towards higher lane ids);
//   - lanes are numbered 0..lane_count()-1;
//   - Frenet coordinates (s, r) of a lane: s along the lane from its start, r lateral, positive
//     towards +y.

#include <optional>
#include <span>

#include "mthrl/export.hpp"

namespace mthrl {

struct VehicleState {
  int id = -1;  // stable within an episode; the ego is 0
  double x = 0, y = 0;
  double heading = 0;  // rad
  double speed = 0;    // m/s along the heading
  double length = 5, width = 2;
  int lane = -1;  // closest lane
  bool crashed = false;

  MTHRL_API double vx() const;  // speed * cos(heading)
  MTHRL_API double vy() const;  // speed * sin(heading)
};

struct Frenet {
  double s = 0;  // longitudinal position along the lane
  double r = 0;  // lateral offset from the centreline, positive towards +y
};

enum class Side { kFront, kRear };

// Why an episode must end for safety reasons (the paper's violation flag).
struct Violation {
  bool collision = false;
  bool off_road = false;
  bool any() const { return collision || off_road; }
};

class MTHRL_API DrivingScene {
 public:
  virtual ~DrivingScene();

  // --- Road geometry ---
  virtual int lane_count() const = 0;
  virtual double lane_width(int lane) const = 0;
  virtual double speed_limit(int lane) const = 0;
  virtual Frenet to_frenet(int lane, double x, double y) const = 0;
  // World position of Frenet point (s, r) of a lane.
  virtual void from_frenet(int lane, Frenet f, double* x, double* y) const = 0;
  virtual double lane_heading(int lane, double s) const = 0;

  // --- Vehicles ---
  virtual const VehicleState& ego() const = 0;
  // Every vehicle, ego first (index 0).
  virtual std::span<const VehicleState> vehicles() const = 0;
  // The nearest vehicle ahead of (kFront) or behind (kRear) the ego in `lane`, by Frenet s on that
  // lane; std::nullopt when the lane does not exist or is empty on that side.
  virtual std::optional<VehicleState> neighbour(int lane, Side side) const = 0;
  // Signed lateral offset of the ego from its current lane's centreline.
  virtual double ego_centre_offset() const = 0;
  // Time to collision with the leader in `lane`: gap / closing speed, or `cap` when there is no
  // leader or it is not closing. Gap is bumper to bumper.
  virtual double ttc_to_leader(int lane, double cap) const = 0;
  virtual Violation violation() const = 0;
  // Constant-velocity prediction of vehicle `index` (into vehicles()) `dt` seconds ahead.
  virtual VehicleState predict(int index, double dt) const = 0;

  // Simulated time since reset [s].
  virtual double time() const = 0;
};

}  // namespace mthrl
