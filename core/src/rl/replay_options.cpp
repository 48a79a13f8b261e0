#include "mthrl/rl/replay_options.hpp"

namespace mthrl::rl {

const KeyTable<ReplayOptions>& replay_keys() {
  static const KeyTable<ReplayOptions> table = [] {
    KeyTable<ReplayOptions> t = {
        KeySpec::real("gamma", &ReplayOptions::gamma)
            .in_range(0, 1)
            .doc("discount per unit of Transition::steps (a low-level step, or a high-level "
                 "decision)"),
        KeySpec::integer("batch_size", &ReplayOptions::batch_size)
            .in_range(1, 1 << 16)
            .doc("transitions per gradient step"),
        KeySpec::integer("buffer_size", &ReplayOptions::buffer_size)
            .at_least(1)
            .doc("replay capacity in transitions, preallocated"),
    };
    t.include("train", &ReplayOptions::train, train_cadence_keys());
    t.include("target", &ReplayOptions::target, target_sync_keys());
    return t;
  }();
  return table;
}

}  // namespace mthrl::rl
