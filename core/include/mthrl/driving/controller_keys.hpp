#pragma once
// Key tables of the rule-based controllers, declared once so that every plugin that configures
// an IDM or a Stanley tracker (the rule policy, the APF safety module's prior) spells and
// documents them the same way:
//
//   table.include("idm", &Options::idm, driving::idm_keys());
//   table.include("stanley", &Options::stanley, driving::stanley_keys());
//
//   idm.comfort_acc_max (3), idm.comfort_acc_min (-5), idm.distance_wanted (10 m),
//   idm.time_wanted (1.5 s), idm.delta (4), idm.acc_max (6)               -> IdmParams
//   stanley.gain (0.5), stanley.max_steering (pi/6)                        -> StanleyOptions

#include "mthrl/config/key_table.hpp"
#include "mthrl/driving/idm.hpp"
#include "mthrl/driving/stanley.hpp"
#include "mthrl/export.hpp"

namespace mthrl::driving {

MTHRL_API const KeyTable<IdmParams>& idm_keys();
MTHRL_API const KeyTable<StanleyOptions>& stanley_keys();

}  // namespace mthrl::driving
