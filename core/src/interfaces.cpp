// Out-of-line destructors: they anchor each interface's vtable and type information in
// libmthrl_core, so the host and every plugin agree on one type identity (and the host's
// dynamic_cast to a capability interface finds it in objects made by a plugin). Also the defaults
// of the optional virtuals.

#include <stdexcept>

#include "mthrl/action_value.hpp"
#include "mthrl/bootstrap_target.hpp"
#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/plugin.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/safety.hpp"
#include "mthrl/scene_consumer.hpp"
#include "mthrl/target_policy.hpp"

namespace mthrl {

PluginObject::~PluginObject() = default;
Env::~Env() = default;
void Env::save_state(std::ostream&) const {
  throw std::logic_error("this env cannot save its state (it does not implement Env::save_state)");
}
void Env::load_state(std::istream&) {
  throw std::logic_error("this env cannot load a state (it does not implement Env::load_state)");
}
Policy::~Policy() = default;
void Policy::setup(const PolicySetup&) {}
void Policy::observe(const Transition&) {}
UpdateStats Policy::update() { return {}; }
void Policy::save_state(std::ostream&) const {}
void Policy::load_state(std::istream&) {}
Guidance::~Guidance() = default;
HighActionSpace Guidance::action_space(const DrivingScene& scene) const {
  HighActionSpace space;
  action_space_into(scene, space);
  return space;
}
HighAction Guidance::inverse(const MotionGuidance& guidance, const DrivingScene& scene) const {
  HighAction action;
  inverse_into(guidance, scene, action);
  return action;
}
MotionGuidance Guidance::build(const HighAction& action, const DrivingScene& scene) const {
  MotionGuidance guidance;
  build_into(action, scene, guidance);
  return guidance;
}
void Guidance::update_and_encode(MotionGuidance& guidance, const DrivingScene& scene,
                                 std::span<float> out) const {
  update(guidance, scene);
  encode(guidance, out);
}
Safety::~Safety() = default;
void Safety::setup(const SafetySetup&) {}
void Safety::begin_episode(std::int64_t, ActMode) {}
RiskReport Safety::risk(const MotionGuidance& guidance, const DrivingScene& scene) const {
  RiskReport out;
  risk_into(guidance, scene, out);
  return out;
}
void Safety::save_state(std::ostream&) const {}
void Safety::load_state(std::istream&) {}
ActionValueQuery::~ActionValueQuery() = default;
SceneConsumer::~SceneConsumer() = default;
BootstrapTarget::~BootstrapTarget() = default;
TargetPolicy::~TargetPolicy() = default;

}  // namespace mthrl
