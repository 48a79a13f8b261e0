#include "continuous_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "mthrl/tracking/action_check.hpp"
#include "mthrl/tracking/ego_frame.hpp"
#include "mthrl/tracking/lane_options.hpp"

namespace mthrl::continuous {

namespace {

// The lane whose centreline is nearest the point (x, y) of `origin`'s frame.
int nearest_lane(const DrivingScene& scene, const FrenetOrigin& origin, double x, double y) {
  double wx = 0, wy = 0;
  tracking::frame_to_world(scene, origin, {x, y, 0, 0, 0}, &wx, &wy);
  int best = 0;
  for (int lane = 1; lane < scene.lane_count(); ++lane) {
    if (std::abs(scene.to_frenet(lane, wx, wy).r) < std::abs(scene.to_frenet(best, wx, wy).r)) {
      best = lane;
    }
  }
  return best;
}

}  // namespace

ContinuousGuidance::ContinuousGuidance(const Options& options)
    : PathGuidanceBase(1, options.sampling, options.encoding), options_(options) {}

HighActionSpace ContinuousGuidance::action_space(const DrivingScene& scene) const {
  const VehicleState& ego = scene.ego();
  const FrenetOrigin origin = tracking::ego_origin(scene, ego.lane);
  const tracking::DistanceInterval x =
      tracking::distance_bounds(scene.lane_width(ego.lane), ego.speed, options_.bounds);
  const int n = scene.lane_count();
  const double y_low =
      tracking::lane_centre_offset(scene, origin, tracking::target_lane(ego.lane, 0, n));
  const double y_high = tracking::lane_centre_offset(
      scene, origin, tracking::target_lane(ego.lane, tracking::kLaneOptionCount - 1, n));
  return {{{"target", {x.low, y_low}, {x.high, y_high}}}};
}

MotionGuidance ContinuousGuidance::build(const HighAction& action,
                                         const DrivingScene& scene) const {
  const HighAction clamped = tracking::clamp_action(action, action_space(scene));
  const VehicleState& ego = scene.ego();
  const FrenetOrigin origin = tracking::ego_origin(scene, ego.lane);
  const double x = clamped.params[0], y = clamped.params[1];
  const tracking::Quintic path = tracking::solve_quintic(
      tracking::target_conditions(tracking::ego_heading_in_lane(scene, ego.lane), x, y));

  MotionGuidance g = tracking::make_path_guidance(path, origin, nearest_lane(scene, origin, x, y),
                                                  ego.speed, options_.sampling);
  g.action = clamped;
  g.observed = clamped;
  return g;
}

HighAction ContinuousGuidance::inverse(const MotionGuidance& guidance, const DrivingScene&) const {
  return {0, {std::max(0.0, guidance.target.x), guidance.target.y}};
}

}  // namespace mthrl::continuous
