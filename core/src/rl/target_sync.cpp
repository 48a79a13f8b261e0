#include "mthrl/rl/target_sync.hpp"

#include "mthrl/nn/target_update.hpp"

namespace mthrl::rl {

bool TargetSync::after_update(std::int64_t update, const nn::ParameterList<float>& target,
                              const nn::ParameterList<float>& online) const {
  if (mode == TargetMode::kPolyak) {
    nn::polyak_update(target, online, static_cast<float>(tau));
    return true;
  }
  if (update % period != 0) return false;
  nn::hard_update(target, online);
  return true;
}

std::vector<KeySpec> target_sync_keys(const TargetSync& d) {
  return {
      KeySpec::choice("target.update", d.mode == TargetMode::kPolyak ? "polyak" : "hard",
                      {"polyak", "hard"})
          .doc("target network update: Polyak averaging every step, or a copy every period"),
      KeySpec::real("target.tau", d.tau)
          .in_range(0, 1)
          .doc("Polyak rate: target = (1 - tau) target + tau online"),
      KeySpec::integer("target.period", d.period)
          .at_least(1)
          .doc("gradient steps between hard target copies"),
  };
}

TargetSync read_target_sync(const Settings& s) {
  TargetSync out;
  out.mode = s.string("target.update") == "hard" ? TargetMode::kHard : TargetMode::kPolyak;
  out.tau = s.real("target.tau");
  out.period = s.integer("target.period");
  return out;
}

}  // namespace mthrl::rl
