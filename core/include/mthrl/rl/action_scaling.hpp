#pragma once
// Maps a box of continuous actions to the unit box [-1, 1]^n in which the continuous learners
// (td3, sac, ppo) work: their networks end in tanh (or are clipped there), their noise scales are
// fractions of the half-range ("0.1 max_a"), and their replay stores unit actions.
//
//   rl::ActionScaling scale(setup.continuous);     // throws unless low < high, all finite
//   scale.to_physical(unit, out.continuous);        // centre + half * u
//   scale.to_unit(transition.action.continuous, u); // clip((x - centre) / half, -1, 1)

#include <span>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/policy.hpp"

namespace mthrl::rl {

class MTHRL_API ActionScaling {
 public:
  ActionScaling() = default;
  explicit ActionScaling(const Bounds& bounds);

  std::size_t size() const { return centre_.size(); }
  void to_physical(std::span<const float> unit, std::span<double> physical) const;
  void to_unit(std::span<const double> physical, std::span<float> unit) const;

 private:
  std::vector<double> centre_;
  std::vector<double> half_;
};

}  // namespace mthrl::rl
