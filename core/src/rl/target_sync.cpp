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

const KeyTable<TargetSync>& target_sync_keys() {
  static const KeyTable<TargetSync> table = {
      KeySpec::choice("update", &TargetSync::mode,
                      {{"polyak", TargetMode::kPolyak}, {"hard", TargetMode::kHard}})
          .doc("target network update: Polyak averaging every step, or a copy every period"),
      KeySpec::real("tau", &TargetSync::tau)
          .in_range(0, 1)
          .doc("Polyak rate: target = (1 - tau) target + tau online"),
      KeySpec::integer("period", &TargetSync::period)
          .at_least(1)
          .doc("gradient steps between hard target copies"),
  };
  return table;
}

}  // namespace mthrl::rl
