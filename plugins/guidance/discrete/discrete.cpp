// discrete: behaviours {left, keep, right} (optionally x {slower, keep, faster}) mapped to
// fixed-shape lane-change paths and target speeds. See README.md.

#include <algorithm>
#include <memory>
#include <string>

#include "discrete_guidance.hpp"
#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::discrete {

namespace {

const KeyTable<Options>& keys() {
  static const KeyTable<Options> table = [] {
    KeyTable<Options> t = {
        KeySpec::boolean("speed_options", &Options::speed_options)
            .doc("also choose {slower, keep, faster}: 9 options instead of 3"),
        KeySpec::real_list("target_speeds", &Options::target_speeds)
            .at_least(0)
            .doc("ascending ladder of target speeds [m/s]"),
        KeySpec::real("lane_change_time", &Options::lane_change_time)
            .above(0)
            .doc("the path reaches the target-lane centre after this long [s]"),
        KeySpec::real("min_distance", &Options::min_distance)
            .above(0)
            .doc("shortest path to the target-lane centre [m]"),
    };
    t.include(guidance::path_keys<Options>());
    t.check("target_speeds", [](const Options& o) {
      const bool ascending = std::is_sorted(o.target_speeds.begin(), o.target_speeds.end());
      return ascending ? std::string() : std::string("must be ascending");
    });
    return t;
  }();
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kGuidance,
                                  "discrete",
                                  "1.0.0",
                                  "discrete lane/speed behaviours: fixed lane-change paths",
                                  keys().specs(),
                                  make_factory<DiscreteGuidance>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::discrete

MTHRL_PLUGIN(mthrl::discrete::describe)
