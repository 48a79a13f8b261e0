#include "hybrid_quintic_guidance.hpp"

#include <algorithm>

#include "mthrl/guidance/action_check.hpp"
#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/guidance/lane_options.hpp"

namespace mthrl::hybrid_quintic {

namespace {

// What option o asks for from the ego at `origin`: its target lane, the lateral offset of that
// lane's centre and the bounds of a_h.
struct OptionTarget {
  int lane = 0;
  double offset = 0;
  guidance::DistanceInterval distance;
};

OptionTarget option_target(const DrivingScene& scene, const FrenetOrigin& origin, int option,
                           const guidance::DistanceBoundsOptions& bounds) {
  const VehicleState& ego = scene.ego();
  OptionTarget t;
  t.lane = guidance::target_lane(ego.lane, option, scene.lane_count());
  t.offset = guidance::lane_centre_offset(scene, origin, t.lane);
  t.distance = guidance::distance_bounds(t.offset, ego.speed, bounds);
  return t;
}

}  // namespace

HybridQuinticGuidance::HybridQuinticGuidance(const Options& options)
    : PathGuidanceBase(guidance::kLaneOptionCount, options.sampling, options.encoding),
      options_(options) {}

void HybridQuinticGuidance::action_space_into(const DrivingScene& scene,
                                              HighActionSpace& out) const {
  const FrenetOrigin origin = guidance::ego_origin(scene, scene.ego().lane);
  out.options.resize(guidance::kLaneOptionCount);
  for (int o = 0; o < guidance::kLaneOptionCount; ++o) {
    const guidance::DistanceInterval d = option_target(scene, origin, o, options_.bounds).distance;
    HighActionSpace::Option& option = out.options[o];
    option.name = guidance::lane_option_name(o);
    option.params.low.assign(1, d.low);
    option.params.high.assign(1, d.high);
    if (options_.acceleration_parameter) {
      option.params.low.push_back(-options_.max_acceleration);
      option.params.high.push_back(options_.max_acceleration);
    }
  }
}

void HybridQuinticGuidance::build_into(const HighAction& action, const DrivingScene& scene,
                                       MotionGuidance& out) const {
  // Only the chosen option's bounds are needed: action_space() would compute all three.
  guidance::check_action_shape(action, guidance::kLaneOptionCount,
                               options_.acceleration_parameter ? 2 : 1);
  const VehicleState& ego = scene.ego();
  const FrenetOrigin origin = guidance::ego_origin(scene, ego.lane);
  const OptionTarget target = option_target(scene, origin, action.option, options_.bounds);
  const double distance =
      guidance::clamp_parameter(action, 0, target.distance.low, target.distance.high);
  const guidance::QuinticConditions conditions = guidance::target_conditions(
      guidance::ego_heading_in_lane(scene, ego.lane), distance, target.offset);
  const BvpResult bvp = solve_quintic_bvp(conditions, options_.bvp);

  guidance::fill_path_guidance(bvp.path, origin, target.lane, ego.speed, options_.sampling, out);
  out.action.option = guidance::lane_option(ego.lane, target.lane);
  out.action.params.assign(1, bvp.path.length);
  if (options_.acceleration_parameter) {
    out.action.params.push_back(guidance::clamp_parameter(action, 1, -options_.max_acceleration,
                                                          options_.max_acceleration));
  }
  out.observed = out.action;
}

void HybridQuinticGuidance::inverse_into(const MotionGuidance& guidance, const DrivingScene& scene,
                                         HighAction& out) const {
  out.option = guidance::lane_option(scene.ego().lane, guidance.target_lane);
  out.params.assign(1, std::max(0.0, guidance.target.x));
  // The acceleration is a command, not a property of the path: it stays what was asked.
  if (options_.acceleration_parameter) out.params.push_back(guidance.action.params.at(1));
}

}  // namespace mthrl::hybrid_quintic
