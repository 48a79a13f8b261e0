#pragma once
// Discrete behaviours (the high level of Gen-H-RL, Class-HRL and MHRL-I): {left, keep, right},
// optionally times {slower, keep, faster}. Each is a lane-change path of fixed shape, the
// closed-form quintic to the target-lane centre over lane_change_time seconds of travel, and a
// target speed from a ladder of levels (highway-env's [20, 25, 30] m/s by default).
//
// Option k = lateral * S + speed, S = 3 with speed options (speed 0 slower, 1 keep, 2 faster),
// else S = 1 (speed always keep). The "keep" level is the one nearest the ego's speed; slower
// and faster are the levels below and above it, clamped at the ends of the ladder.

#include <string>
#include <vector>

#include "mthrl/guidance/path_guidance_base.hpp"
#include "mthrl/plugin.hpp"

namespace mthrl::discrete {

struct Options {
  guidance::SamplingOptions sampling;
  guidance::EncodingOptions encoding;
  bool speed_options = false;
  std::vector<double> target_speeds = {20.0, 25.0, 30.0};  // ascending [m/s]
  double lane_change_time = 3.0;  // the path reaches the target lane after this long [s]
  double min_distance = 5.0;      // ... and never in less than this distance [m]
};

class DiscreteGuidance final : public guidance::PathGuidanceBase {
 public:
  explicit DiscreteGuidance(const Options& options);

  // 3 or 9 options without parameters.
  void action_space_into(const DrivingScene& scene, HighActionSpace& out) const override;
  // A lane beyond the road edge means keep, a level beyond the ladder's end means keep (both
  // recorded in guidance.action); an unknown option or any parameter throws
  // std::invalid_argument. Every point's speed is the target speed.
  void build_into(const HighAction& action, const DrivingScene& scene,
                  MotionGuidance& out) const override;

  // Psi^-1: the lateral option from the ego's lane to the target lane; the speed option from
  // the level nearest the ego's speed to the target level (keep once the ego has reached it).
  void inverse_into(const MotionGuidance& guidance, const DrivingScene& scene,
                    HighAction& out) const override;

 private:
  int speed_count() const { return options_.speed_options ? 3 : 1; }
  int nearest_level(double speed) const;
  Options options_;
  std::vector<std::string> names_;  // of the options, in order
};

// The plugin's descriptor (discrete.cpp).
const PluginDescriptor& describe();

}  // namespace mthrl::discrete
