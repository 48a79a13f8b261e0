#pragma once
// Shared by the pac tests: making a configured policy.

#include <memory>
#include <string>

#include "pac_policy.hpp"
#include "support/policy_testing.hpp"

namespace mthrl::pac {

inline std::unique_ptr<PacPolicy> make_pac(const std::string& yaml, const PolicySetup& setup) {
  return testing::policy_from_config<PacPolicy>(describe(), yaml, setup);
}

}  // namespace mthrl::pac
