#pragma once
// The hybrid motion guidance of the paper (Eq. 17 and Sec. IV-A): option o in {-w, 0, +w}
// (left, keep, right: the target lane), parameter a_h = the longitudinal distance of the target
// point, whose lateral coordinate is the target-lane centre. The path from the ego to it is the
// quintic BVP of quintic_bvp.hpp, sampled into g points.

#include "mthrl/guidance/distance_bounds.hpp"
#include "mthrl/guidance/path_guidance_base.hpp"
#include "mthrl/plugin.hpp"
#include "quintic_bvp.hpp"

namespace mthrl::hybrid_quintic {

struct Options {
  guidance::SamplingOptions sampling;
  guidance::EncodingOptions encoding;
  guidance::DistanceBoundsOptions bounds;
  BvpOptions bvp;
  // RL-PTA's action (Table I): each option also carries an acceleration in
  // [-max_acceleration, max_acceleration], which the path ignores and the low level executes
  // (rule controller stanley_acceleration) from guidance.action.params[1].
  bool acceleration_parameter = false;
  double max_acceleration = 3.0;  // [m/s^2]
};

class HybridQuinticGuidance final : public guidance::PathGuidanceBase {
 public:
  explicit HybridQuinticGuidance(const Options& options);

  // Per option, a_h in distance_bounds(r_c, v) for that option's target lane (and the
  // acceleration in +-max_acceleration with acceleration_parameter).
  void action_space_into(const DrivingScene& scene, HighActionSpace& out) const override;
  // Clamps a_h into the bounds and an option beyond the road edge to "keep" (recorded in
  // guidance.action); throws std::invalid_argument for NaN/inf a_h or an unknown option.
  void build_into(const HighAction& action, const DrivingScene& scene,
                  MotionGuidance& out) const override;

  // Psi^-1: (lane option from the ego's lane to the target lane, max(0, target.x)).
  void inverse_into(const MotionGuidance& guidance, const DrivingScene& scene,
                    HighAction& out) const override;

 private:
  Options options_;
};

// The plugin's descriptor (hybrid_quintic.cpp).
const PluginDescriptor& describe();

}  // namespace mthrl::hybrid_quintic
