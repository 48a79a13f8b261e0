// rule: highway-env's PID controller and IDM + Stanley as policies. See README.md.

#include <memory>

#include "mthrl/driving/controller_keys.hpp"
#include "rule_policy.hpp"

namespace mthrl::rule {

namespace {

using driving::LaneFollowerParams;

const KeyTable<ControllerOptions>& keys() {
  using O = ControllerOptions;
  static const KeyTable<O> table = [] {
    KeyTable<O> t = {
        KeySpec::choice("controller", &O::controller,
                        {{"pid", Controller::kPid},
                         {"idm_stanley", Controller::kIdmStanley},
                         {"stanley_acceleration", Controller::kStanleyAcceleration}})
            .doc("pid: highway-env's lane follower + speed control; idm_stanley: the safety "
                 "prior; stanley_acceleration: Stanley + the guidance's acceleration (RL-PTA)"),
        KeySpec::real("target_speed", &O::target_speed)
            .at_least(0)
            .doc("pid without guidance: speed to hold; idm_stanley: IDM desired speed [m/s]"),
    };
    t.include("pid", &O::lane_follower,
              KeyTable<LaneFollowerParams>{
                  KeySpec::real("tau_acceleration", &LaneFollowerParams::tau_acceleration)
                      .above(0)
                      .doc("speed control a = (v_target - v) / tau [s] (KP_A = 1/tau)"),
                  KeySpec::real("tau_lateral", &LaneFollowerParams::tau_lateral)
                      .above(0)
                      .doc("lateral speed command -r / tau [s]"),
                  KeySpec::real("tau_heading", &LaneFollowerParams::tau_heading)
                      .above(0)
                      .doc("heading rate command wrap(psi_ref - psi) / tau [s]"),
                  KeySpec::real("tau_pursuit", &LaneFollowerParams::tau_pursuit)
                      .at_least(0)
                      .doc("look-ahead time for the lane heading [s]"),
              });
    t.include("idm", &O::idm, driving::idm_keys());
    t.include("stanley", &O::stanley, driving::stanley_keys());
    return t;
  }();
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "rule",
                                  "1.0.0",
                                  "rule-based control: highway-env PID or IDM + Stanley",
                                  keys().specs(),
                                  make_factory<RulePolicy>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::rule

MTHRL_PLUGIN(mthrl::rule::describe)
