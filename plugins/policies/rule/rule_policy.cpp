#include "rule_policy.hpp"

#include <stdexcept>

#include "mthrl/driving/math.hpp"

namespace mthrl::rule {

void RulePolicy::setup(const PolicySetup& setup) {
  if (setup.options != 0 || setup.continuous.size() != 2) {
    throw std::invalid_argument(
        "rule: needs a continuous (steering, acceleration) action and no options, got " +
        std::to_string(setup.continuous.size()) + " continuous values and " +
        std::to_string(setup.options) + " options");
  }
  bounds_ = setup.continuous;
}

void RulePolicy::bind_scene(const DrivingScene* scene, const MotionGuidance* guidance) {
  scene_ = scene;
  guidance_ = guidance;
}

void RulePolicy::act(std::span<const float> /*observation*/, ActMode /*mode*/, PolicyOutput& out) {
  if (bounds_.size() != 2) throw std::logic_error("rule: act() before setup()");
  if (scene_ == nullptr) throw std::logic_error("rule: act() before bind_scene()");
  const ControlCommand c = controller_command(*scene_, guidance_, options_);
  std::span<double> action = out.continuous_only(2);
  action[0] = driving::clip(c.steering, bounds_.low[0], bounds_.high[0]);
  action[1] = driving::clip(c.acceleration, bounds_.low[1], bounds_.high[1]);
}

}  // namespace mthrl::rule
