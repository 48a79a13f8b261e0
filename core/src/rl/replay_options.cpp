#include "mthrl/rl/replay_options.hpp"

namespace mthrl::rl {

std::vector<KeySpec> replay_keys(const ReplayOptions& d) {
  std::vector<KeySpec> k = {
      KeySpec::real("gamma", d.gamma).in_range(0, 1).doc("discount per low-level step"),
      KeySpec::integer("batch_size", d.batch_size)
          .in_range(1, 1 << 16)
          .doc("transitions per gradient step"),
      KeySpec::integer("buffer_size", d.buffer_size)
          .at_least(1)
          .doc("replay capacity in transitions, preallocated"),
  };
  for (auto&& more : {train_cadence_keys(d.train), target_sync_keys(d.target)}) {
    k.insert(k.end(), more.begin(), more.end());
  }
  return k;
}

ReplayOptions read_replay(const Settings& s) {
  return {.gamma = s.real("gamma"),
          .batch_size = static_cast<int>(s.integer("batch_size")),
          .buffer_size = s.integer("buffer_size"),
          .train = read_train_cadence(s),
          .target = read_target_sync(s)};
}

}  // namespace mthrl::rl
