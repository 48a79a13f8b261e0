#include "mthrl/runner/shaping.hpp"

#include <cmath>

#include "mthrl/config/key_table.hpp"
#include "mthrl/guidance.hpp"

namespace mthrl::runner {
namespace {

const KeyTable<Shaping>& key_table() {
  static const KeyTable<Shaping> table = {
      KeySpec::real("guidance_tracking", &Shaping::guidance_tracking)
          .at_least(0)
          .doc("training only: minus this per metre of lateral distance to the guidance path, "
               "each low-level step (not in the paper)"),
      KeySpec::real("violation", &Shaping::violation)
          .at_most(0)
          .doc("training only: added to R^l at a violation, on top of the env's f_v weight "
               "(not in the paper)"),
      KeySpec::real("acceleration_refund", &Shaping::acceleration_refund)
          .at_least(0)
          .doc("training only: plus this per m/s^2 of |acceleration|, each low-level step, a "
               "refund of part of R_c's charge of 0.5 (not in the paper)")
          .omitted_at_default(),
  };
  return table;
}

}  // namespace

std::vector<KeySpec> shaping_keys() { return key_table().specs(); }

Shaping read_shaping(const Settings& settings) { return key_table().read(settings); }

double lateral_tracking_error(const MotionGuidance& guidance) {
  const PathPoint& next = guidance.points.empty() ? guidance.target : guidance.points.front();
  return std::abs(next.y);
}

double shaping_reward(const Shaping& shaping, const ShapedStep& step) {
  double reward = step.violation ? shaping.violation : 0.0;
  if (step.guidance != nullptr) {
    reward -= shaping.guidance_tracking * lateral_tracking_error(*step.guidance);
  }
  return reward + shaping.acceleration_refund * std::abs(step.acceleration);
}

}  // namespace mthrl::runner
