#pragma once
// Shared by the pac tests: making a configured policy.

#include <memory>
#include <string>

#include "mthrl/config/schema.hpp"
#include "pac_policy.hpp"

namespace mthrl::pac {

inline std::unique_ptr<PacPolicy> make_pac(const std::string& yaml, const PolicySetup& setup) {
  std::unique_ptr<PluginObject> object = describe().create(make_settings(describe(), yaml));
  std::unique_ptr<PacPolicy> policy(dynamic_cast<PacPolicy*>(object.release()));
  policy->setup(setup);
  return policy;
}

}  // namespace mthrl::pac
