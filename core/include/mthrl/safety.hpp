#pragma once
// Safety: the interface of safety modules (plugins/safety/*): risk of a guidance, corrections of
// the high and low actions, and safety-aware termination (the paper's Eq. 8-12, 20-22). The
// runner issue fills in the correction contract; risk evaluation is what guidance needs first.

#include "mthrl/guidance.hpp"
#include "mthrl/plugin.hpp"
#include "mthrl/scene.hpp"

namespace mthrl {

struct RiskReport {
  std::vector<double> point_risk;  // per path point
  int risky_points = 0;            // K: points above the threshold
};

class MTHRL_API Safety : public PluginObject {
 public:
  ~Safety() override;

  virtual RiskReport risk(const MotionGuidance& guidance, const DrivingScene& scene) const = 0;
};

}  // namespace mthrl
