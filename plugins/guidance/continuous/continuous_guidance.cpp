#include "continuous_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "mthrl/guidance/action_check.hpp"
#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/guidance/lane_options.hpp"

namespace mthrl::continuous {

namespace {

// The lane whose centreline is nearest the point (x, y) of `origin`'s frame.
int nearest_lane(const DrivingScene& scene, const FrenetOrigin& origin, double x, double y) {
  double wx = 0, wy = 0;
  guidance::frame_to_world(scene, origin, {x, y, 0, 0, 0}, &wx, &wy);
  int best = 0;
  double best_offset = std::abs(scene.to_frenet(0, wx, wy).r);
  for (int lane = 1; lane < scene.lane_count(); ++lane) {
    const double offset = std::abs(scene.to_frenet(lane, wx, wy).r);
    if (offset < best_offset) best = lane, best_offset = offset;
  }
  return best;
}

// The bounds of (x_g, y_g) from the ego at `origin`.
struct TargetBounds {
  guidance::DistanceInterval x;
  double y_low = 0, y_high = 0;
};

TargetBounds target_bounds(const DrivingScene& scene, const FrenetOrigin& origin,
                           const guidance::DistanceBoundsOptions& bounds) {
  const VehicleState& ego = scene.ego();
  const int n = scene.lane_count();
  TargetBounds b;
  b.x = guidance::distance_bounds(scene.lane_width(ego.lane), ego.speed, bounds);
  b.y_low = guidance::lane_centre_offset(scene, origin, guidance::target_lane(ego.lane, 0, n));
  b.y_high = guidance::lane_centre_offset(
      scene, origin, guidance::target_lane(ego.lane, guidance::kLaneOptionCount - 1, n));
  return b;
}

}  // namespace

ContinuousGuidance::ContinuousGuidance(const Options& options)
    : PathGuidanceBase(1, options.sampling, options.encoding), options_(options) {}

void ContinuousGuidance::action_space_into(const DrivingScene& scene, HighActionSpace& out) const {
  const FrenetOrigin origin = guidance::ego_origin(scene, scene.ego().lane);
  const TargetBounds b = target_bounds(scene, origin, options_.bounds);
  out.options.resize(1);
  HighActionSpace::Option& option = out.options[0];
  option.name = "target";
  option.params.low.assign({b.x.low, b.y_low});
  option.params.high.assign({b.x.high, b.y_high});
}

void ContinuousGuidance::build_into(const HighAction& action, const DrivingScene& scene,
                                    MotionGuidance& out) const {
  guidance::check_action_shape(action, 1, 2);
  const VehicleState& ego = scene.ego();
  const FrenetOrigin origin = guidance::ego_origin(scene, ego.lane);
  const TargetBounds b = target_bounds(scene, origin, options_.bounds);
  const double x = guidance::clamp_parameter(action, 0, b.x.low, b.x.high);
  const double y = guidance::clamp_parameter(action, 1, b.y_low, b.y_high);
  const guidance::Quintic path = guidance::solve_quintic(
      guidance::target_conditions(guidance::ego_heading_in_lane(scene, ego.lane), x, y));

  guidance::fill_path_guidance(path, origin, nearest_lane(scene, origin, x, y), ego.speed,
                               options_.sampling, out);
  out.action.option = 0;
  out.action.params.assign({x, y});
  out.observed = out.action;
}

void ContinuousGuidance::inverse_into(const MotionGuidance& guidance, const DrivingScene&,
                                      HighAction& out) const {
  out.option = 0;
  out.params.assign({std::max(0.0, guidance.target.x), guidance.target.y});
}

}  // namespace mthrl::continuous
