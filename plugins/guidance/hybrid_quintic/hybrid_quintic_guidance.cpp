#include "hybrid_quintic_guidance.hpp"

#include <algorithm>

#include "mthrl/tracking/action_check.hpp"
#include "mthrl/tracking/ego_frame.hpp"
#include "mthrl/tracking/lane_options.hpp"

namespace mthrl::hybrid_quintic {

HybridQuinticGuidance::HybridQuinticGuidance(const Options& options)
    : PathGuidanceBase(tracking::kLaneOptionCount, options.sampling, options.encoding),
      options_(options) {}

HighActionSpace HybridQuinticGuidance::action_space(const DrivingScene& scene) const {
  const VehicleState& ego = scene.ego();
  const FrenetOrigin origin = tracking::ego_origin(scene, ego.lane);
  HighActionSpace space;
  for (int o = 0; o < tracking::kLaneOptionCount; ++o) {
    const int lane = tracking::target_lane(ego.lane, o, scene.lane_count());
    const double offset = tracking::lane_centre_offset(scene, origin, lane);
    const tracking::DistanceInterval d =
        tracking::distance_bounds(offset, ego.speed, options_.bounds);
    space.options.push_back({tracking::lane_option_name(o), {d.low}, {d.high}});
  }
  return space;
}

MotionGuidance HybridQuinticGuidance::build(const HighAction& action,
                                            const DrivingScene& scene) const {
  const HighAction clamped = tracking::clamp_action(action, action_space(scene));
  const VehicleState& ego = scene.ego();
  const int lane = tracking::target_lane(ego.lane, clamped.option, scene.lane_count());
  const FrenetOrigin origin = tracking::ego_origin(scene, ego.lane);
  const tracking::QuinticConditions conditions =
      tracking::target_conditions(tracking::ego_heading_in_lane(scene, ego.lane), clamped.params[0],
                                  tracking::lane_centre_offset(scene, origin, lane));
  const BvpResult bvp = solve_quintic_bvp(conditions, options_.bvp);

  MotionGuidance g =
      tracking::make_path_guidance(bvp.path, origin, lane, ego.speed, options_.sampling);
  g.action = {tracking::lane_option(ego.lane, lane), {bvp.path.length}};
  g.observed = g.action;
  return g;
}

HighAction HybridQuinticGuidance::inverse(const MotionGuidance& guidance,
                                          const DrivingScene& scene) const {
  return {tracking::lane_option(scene.ego().lane, guidance.target_lane),
          {std::max(0.0, guidance.target.x)}};
}

}  // namespace mthrl::hybrid_quintic
