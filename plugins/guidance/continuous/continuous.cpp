// continuous: a target point (longitudinal distance, lateral offset) mapped to a quintic path;
// the high level of the Skill-Critic baseline. See README.md.

#include <memory>

#include "continuous_guidance.hpp"
#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::continuous {

namespace {

const KeyTable<Options>& keys() {
  static const KeyTable<Options> table = guidance::bounded_path_keys<Options>();
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kGuidance,
                                  "continuous",
                                  "1.0.0",
                                  "continuous target-point guidance: closed-form quintic path",
                                  keys().specs(),
                                  make_factory<ContinuousGuidance>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::continuous

MTHRL_PLUGIN(mthrl::continuous::describe)
