#pragma once
// HighActionMap: between a high-level policy, which works on normalised values in [-1, 1], and
// a guidance, whose action space (Eq. 17) has bounds that change from state to state.
//
// The shape of the policy follows from the guidance's options (their number and parameter
// counts never depend on the state):
//   kDiscrete    no option has parameters: a discrete policy over the options (dqn);
//   kContinuous  one option with parameters: a continuous policy over them (td3, sac as
//                Skill-Critic's high level), always option 0;
//   kHybrid      several options with parameters: a hybrid policy (pac) whose output holds the
//                parameters of every option (ParamLayout).
//
//   HighActionMap map(guidance.action_space(scene));
//   policy.setup(map.policy_setup(observation_size, seed));
//   ...
//   guidance.action_space_into(scene, space);                  // bounds at this state
//   map.to_action(out, space, action);                         // x = low + (u + 1)/2 (high - low)
//   guidance.build_into(action, scene, g);                     // may clamp: g.action is executed
//   map.to_executed(out, g.action, space, stored);             // what D^h stores
//
// D^h stores the normalised parameters that were actually executed: the executed option, and
// its block mapped back from the guidance's (clamped, possibly corrected) action, so never a
// value outside [-1, 1]; the other options' blocks keep the policy's values.

#include <cstdint>
#include <span>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/policy.hpp"

namespace mthrl::runner {

enum class HighShape { kDiscrete, kContinuous, kHybrid };

class MTHRL_API HighActionMap {
 public:
  HighActionMap() = default;
  // Throws std::invalid_argument for a space without options.
  explicit HighActionMap(const HighActionSpace& space);

  HighShape shape() const { return shape_; }
  int options() const { return layout_.options(); }
  const ParamLayout& layout() const { return layout_; }
  // Values a policy outputs besides its option: every option's parameters (hybrid), the
  // parameters of the one option (continuous), none (discrete).
  std::size_t value_count() const { return layout_.total(); }

  // The policy's spaces: options and [-1, 1] bounds per the shape.
  PolicySetup policy_setup(std::size_t observation_size, std::uint64_t seed) const;

  // The physical action of a policy's choice at the bounds of `space`. `values` are the
  // policy's normalised values (PolicyOutput::params for a hybrid policy, ::continuous for a
  // continuous one, empty for a discrete one); `option` is ignored for a continuous policy.
  void to_action(int option, std::span<const double> values, const HighActionSpace& space,
                 HighAction& out) const;
  void to_action(const PolicyOutput& selected, const HighActionSpace& space, HighAction& out) const;
  // The normalised output that D^h stores for `executed` (the guidance's action), starting from
  // the policy's `selected` output.
  void to_executed(const PolicyOutput& selected, const HighAction& executed,
                   const HighActionSpace& space, PolicyOutput& out) const;

 private:
  void check_space(const HighActionSpace& space) const;

  HighShape shape_ = HighShape::kDiscrete;
  ParamLayout layout_;
};

}  // namespace mthrl::runner
