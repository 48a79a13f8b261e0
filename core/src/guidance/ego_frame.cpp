#include "mthrl/guidance/ego_frame.hpp"

#include "mthrl/driving/math.hpp"

namespace mthrl::guidance {

FrenetOrigin ego_origin(const DrivingScene& scene, int lane) {
  const VehicleState& ego = scene.ego();
  const Frenet f = scene.to_frenet(lane, ego.x, ego.y);
  return {lane, f.s, f.r, scene.time()};
}

double ego_heading_in_lane(const DrivingScene& scene, int lane) {
  const VehicleState& ego = scene.ego();
  const double s = scene.to_frenet(lane, ego.x, ego.y).s;
  return driving::wrap_to_pi(ego.heading - scene.lane_heading(lane, s));
}

double lane_centre_offset(const DrivingScene& scene, const FrenetOrigin& origin, int lane) {
  const VehicleState& ego = scene.ego();
  // The centre of `lane` abreast of the ego, seen from the reference lane.
  const double s_lane = scene.to_frenet(lane, ego.x, ego.y).s;
  double x = 0, y = 0;
  scene.from_frenet(lane, {s_lane, 0.0}, &x, &y);
  return scene.to_frenet(origin.lane, x, y).r - origin.r;
}

void frame_to_world(const DrivingScene& scene, const FrenetOrigin& origin, const PathPoint& point,
                    double* x, double* y) {
  scene.from_frenet(origin.lane, {origin.s + point.x, origin.r + point.y}, x, y);
}

}  // namespace mthrl::guidance
