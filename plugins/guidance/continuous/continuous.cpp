// continuous: a target point (longitudinal distance, lateral offset) mapped to a quintic path;
// the high level of the Skill-Critic baseline. See README.md.

#include <memory>

#include "continuous_guidance.hpp"
#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::continuous {

namespace {

std::vector<KeySpec> keys() {
  std::vector<KeySpec> k = guidance::path_keys();
  guidance::append_keys(k, guidance::distance_bound_keys());
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  return std::make_unique<ContinuousGuidance>(Options{
      guidance::read_sampling(s), guidance::read_encoding(s), guidance::read_distance_bounds(s)});
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kGuidance,
                                  "continuous",
                                  "1.0.0",
                                  "continuous target-point guidance: closed-form quintic path",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::continuous

MTHRL_PLUGIN(mthrl::continuous::describe)
