#include "mthrl/runner/shaping.hpp"

#include <algorithm>
#include <cmath>

#include "mthrl/config/key_table.hpp"
#include "mthrl/guidance.hpp"

namespace mthrl::runner {
namespace {

KeyTable<Shaping> make_key_table() {
  KeyTable<Shaping> table = {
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
      KeySpec::integer("acceleration_refund_fade", &Shaping::acceleration_refund_fade)
          .at_least(0)
          .omitted_at_default()
          .doc("training episodes over which the acceleration refund falls linearly to 0; 0: it "
               "never falls (not in the paper)"),
  };
  table.check("acceleration_refund_fade", [](const Shaping& s) {
    return s.acceleration_refund_fade > 0 && s.acceleration_refund == 0
               ? "fades no refund: acceleration_refund is 0"
               : "";
  });
  return table;
}

const KeyTable<Shaping>& key_table() {
  static const KeyTable<Shaping> table = make_key_table();
  return table;
}

}  // namespace

std::vector<KeySpec> shaping_keys() { return key_table().specs(); }

Shaping read_shaping(const Settings& settings) { return key_table().read(settings); }

double lateral_tracking_error(const MotionGuidance& guidance) {
  const PathPoint& next = guidance.points.empty() ? guidance.target : guidance.points.front();
  return std::abs(next.y);
}

double acceleration_refund_in(const Shaping& shaping, std::int64_t training_episode) {
  if (shaping.acceleration_refund_fade == 0) return shaping.acceleration_refund;
  const double left = 1.0 - static_cast<double>(training_episode) /
                                static_cast<double>(shaping.acceleration_refund_fade);
  return shaping.acceleration_refund * std::max(0.0, left);
}

double shaping_reward(const Shaping& shaping, const ShapedStep& step) {
  double reward = step.violation ? shaping.violation : 0.0;
  if (step.guidance != nullptr) {
    reward -= shaping.guidance_tracking * lateral_tracking_error(*step.guidance);
  }
  return reward +
         acceleration_refund_in(shaping, step.training_episode) * std::abs(step.acceleration);
}

}  // namespace mthrl::runner
