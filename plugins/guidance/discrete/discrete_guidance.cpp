#include "discrete_guidance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mthrl/guidance/action_check.hpp"
#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/guidance/lane_options.hpp"

namespace mthrl::discrete {

namespace {

const char* const kSpeedNames[] = {"slower", "keep", "faster"};
constexpr int kKeepSpeed = 1;

}  // namespace

DiscreteGuidance::DiscreteGuidance(const Options& options)
    : PathGuidanceBase(guidance::kLaneOptionCount * (options.speed_options ? 3 : 1),
                       options.sampling, options.encoding),
      options_(options) {
  if (!std::is_sorted(options_.target_speeds.begin(), options_.target_speeds.end())) {
    throw std::invalid_argument("discrete: target_speeds must be ascending");
  }
  for (int lateral = 0; lateral < guidance::kLaneOptionCount; ++lateral) {
    for (int speed = 0; speed < speed_count(); ++speed) {
      std::string name = guidance::lane_option_name(lateral);
      if (options_.speed_options) name += std::string("/") + kSpeedNames[speed];
      names_.push_back(name);
    }
  }
}

int DiscreteGuidance::nearest_level(double speed) const {
  const std::vector<double>& levels = options_.target_speeds;
  int best = 0;
  for (int i = 1; i < static_cast<int>(levels.size()); ++i) {
    if (std::abs(levels[i] - speed) < std::abs(levels[best] - speed)) best = i;
  }
  return best;
}

void DiscreteGuidance::action_space_into(const DrivingScene&, HighActionSpace& out) const {
  out.options.resize(names_.size());
  for (std::size_t k = 0; k < names_.size(); ++k) {
    out.options[k].name = names_[k];
    out.options[k].params.low.clear();
    out.options[k].params.high.clear();
  }
}

void DiscreteGuidance::build_into(const HighAction& action, const DrivingScene& scene,
                                  MotionGuidance& out) const {
  guidance::check_action_shape(action, guidance::kLaneOptionCount * speed_count(), 0);
  const VehicleState& ego = scene.ego();
  const int lateral = action.option / speed_count();
  const int speed = options_.speed_options ? action.option % speed_count() : kKeepSpeed;
  const int lane = guidance::target_lane(ego.lane, lateral, scene.lane_count());
  const int keep_level = nearest_level(ego.speed);
  const int level = std::clamp(keep_level + speed - kKeepSpeed, 0,
                               static_cast<int>(options_.target_speeds.size()) - 1);

  const FrenetOrigin origin = guidance::ego_origin(scene, ego.lane);
  const double distance = std::max(
      options_.min_distance,
      options_.lane_change_time * std::max(options_.sampling.min_speed, std::abs(ego.speed)));
  const guidance::Quintic path = guidance::solve_quintic(
      guidance::target_conditions(guidance::ego_heading_in_lane(scene, ego.lane), distance,
                                  guidance::lane_centre_offset(scene, origin, lane)));

  guidance::fill_path_guidance(path, origin, lane, ego.speed, options_.sampling, out);
  const double target_speed = options_.target_speeds[level];
  out.target.speed = target_speed;
  for (PathPoint& p : out.points) p.speed = target_speed;
  inverse_into(out, scene, out.action);
  out.observed = out.action;
}

void DiscreteGuidance::inverse_into(const MotionGuidance& guidance, const DrivingScene& scene,
                                    HighAction& out) const {
  const VehicleState& ego = scene.ego();
  const int lateral = guidance::lane_option(ego.lane, guidance.target_lane);
  out.params.clear();
  out.option = lateral;
  if (!options_.speed_options) return;
  const int step =
      std::clamp(nearest_level(guidance.target.speed) - nearest_level(ego.speed), -1, 1);
  out.option = lateral * speed_count() + kKeepSpeed + step;
}

}  // namespace mthrl::discrete
