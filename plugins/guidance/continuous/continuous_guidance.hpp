#pragma once
// Purely continuous motion guidance (the Skill-Critic baseline's high level): one option whose
// parameters are the target point (x_g, y_g) in the ego's Frenet frame; the path to it is the
// closed-form quintic arriving parallel to the lane.

#include "mthrl/guidance/distance_bounds.hpp"
#include "mthrl/guidance/path_guidance_base.hpp"
#include "mthrl/plugin.hpp"

namespace mthrl::continuous {

struct Options {
  guidance::SamplingOptions sampling;
  guidance::EncodingOptions encoding;
  guidance::DistanceBoundsOptions bounds;
};

class ContinuousGuidance final : public guidance::PathGuidanceBase {
 public:
  explicit ContinuousGuidance(const Options& options);

  // One option, "target": x_g in distance_bounds(lane width, v); y_g between the centres of the
  // lanes left and right of the ego's (its own lane's centre at a road edge).
  void action_space_into(const DrivingScene& scene, HighActionSpace& out) const override;
  // Clamps (x_g, y_g) into the bounds; throws std::invalid_argument for NaN/inf parameters.
  // The target lane is the lane whose centre is nearest the target point.
  void build_into(const HighAction& action, const DrivingScene& scene,
                  MotionGuidance& out) const override;

  // Psi^-1: (0, (max(0, target.x), target.y)) in the current frame.
  void inverse_into(const MotionGuidance& guidance, const DrivingScene& scene,
                    HighAction& out) const override;

 private:
  Options options_;
};

// The plugin's descriptor (continuous.cpp).
const PluginDescriptor& describe();

}  // namespace mthrl::continuous
