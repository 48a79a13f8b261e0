#pragma once
// RulePolicy: a rule-based controller (rule_controllers.hpp) behind the Policy interface. It
// acts on the scene and guidance bound with bind_scene() (mthrl/scene_consumer.hpp), not on
// the observation, and learns nothing (observe/update/save/load keep Policy's defaults).
//
// Spaces: a continuous action (steering [rad], acceleration [m/s^2]) in that order, the layout
// of the driving envs; no discrete options. The command is clipped to the setup's bounds (the
// paper's [-pi/6, pi/6] x [-3, 3]).

#include "mthrl/policy.hpp"
#include "mthrl/scene_consumer.hpp"
#include "rule_controllers.hpp"

namespace mthrl::rule {

class RulePolicy : public Policy, public SceneConsumer {
 public:
  explicit RulePolicy(const ControllerOptions& options) : options_(options) {}

  // Throws std::invalid_argument unless the setup has a 2-D continuous action and no options.
  void setup(const PolicySetup& setup) override;
  // Throws std::logic_error before setup() or bind_scene(). The mode does not matter: a rule
  // is deterministic.
  void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) override;
  void bind_scene(const DrivingScene* scene, const MotionGuidance* guidance) override;

  const ControllerOptions& options() const { return options_; }

 private:
  ControllerOptions options_;
  Bounds bounds_;
  const DrivingScene* scene_ = nullptr;
  const MotionGuidance* guidance_ = nullptr;
};

// The plugin's descriptor (rule.cpp).
const PluginDescriptor& describe();

}  // namespace mthrl::rule
