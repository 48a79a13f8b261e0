// discrete: behaviours {left, keep, right} (optionally x {slower, keep, faster}) mapped to
// fixed-shape lane-change paths and target speeds. See README.md.

#include <memory>

#include "discrete_guidance.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::discrete {

namespace {

std::vector<KeySpec> keys() {
  const Options d;
  std::vector<KeySpec> k = {
      KeySpec::boolean("speed_options", d.speed_options)
          .doc("also choose {slower, keep, faster}: 9 options instead of 3"),
      KeySpec::real_list("target_speeds", d.target_speeds)
          .at_least(0)
          .doc("ascending ladder of target speeds [m/s]"),
      KeySpec::real("lane_change_time", d.lane_change_time)
          .above(0)
          .doc("the path reaches the target-lane centre after this long [s]"),
      KeySpec::real("min_distance", d.min_distance)
          .above(0)
          .doc("shortest path to the target-lane centre [m]"),
  };
  guidance::append_keys(k, guidance::path_keys());
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Options o;
  o.sampling = guidance::read_sampling(s);
  o.encoding = guidance::read_encoding(s);
  o.speed_options = s.boolean("speed_options");
  o.target_speeds = s.reals("target_speeds");
  o.lane_change_time = s.real("lane_change_time");
  o.min_distance = s.real("min_distance");
  if (!std::is_sorted(o.target_speeds.begin(), o.target_speeds.end())) {
    throw ConfigError(s.where("target_speeds"), s.path("target_speeds"), "must be ascending");
  }
  return std::make_unique<DiscreteGuidance>(o);
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kGuidance,
                                  "discrete",
                                  "1.0.0",
                                  "discrete lane/speed behaviours: fixed lane-change paths",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::discrete

MTHRL_PLUGIN(mthrl::discrete::describe)
