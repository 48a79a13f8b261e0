// rule: highway-env's PID controller and IDM + Stanley as policies. See README.md.

#include <memory>

#include "rule_policy.hpp"

namespace mthrl::rule {

namespace {

std::vector<KeySpec> keys() {
  const ControllerOptions d;
  return {
      KeySpec::choice("controller", "pid", {"pid", "idm_stanley"})
          .doc("pid: highway-env's lane follower + speed control; idm_stanley: the safety prior"),
      KeySpec::real("target_speed", d.target_speed)
          .at_least(0)
          .doc("pid without guidance: speed to hold; idm_stanley: IDM desired speed [m/s]"),
      KeySpec::real("pid.tau_acceleration", d.lane_follower.tau_acceleration)
          .above(0)
          .doc("speed control a = (v_target - v) / tau [s] (KP_A = 1/tau)"),
      KeySpec::real("pid.tau_lateral", d.lane_follower.tau_lateral)
          .above(0)
          .doc("lateral speed command -r / tau [s]"),
      KeySpec::real("pid.tau_heading", d.lane_follower.tau_heading)
          .above(0)
          .doc("heading rate command wrap(psi_ref - psi) / tau [s]"),
      KeySpec::real("pid.tau_pursuit", d.lane_follower.tau_pursuit)
          .at_least(0)
          .doc("look-ahead time for the lane heading [s]"),
      KeySpec::real("idm.comfort_acc_max", d.idm.comfort_acc_max).above(0).doc("a_max [m/s^2]"),
      KeySpec::real("idm.comfort_acc_min", d.idm.comfort_acc_min).below(0).doc("-b [m/s^2]"),
      KeySpec::real("idm.distance_wanted", d.idm.distance_wanted)
          .at_least(0)
          .doc("d0, centre to centre [m]"),
      KeySpec::real("idm.time_wanted", d.idm.time_wanted).at_least(0).doc("T [s]"),
      KeySpec::real("idm.delta", d.idm.delta).above(0).doc("acceleration exponent"),
      KeySpec::real("idm.acc_max", d.idm.acc_max).above(0).doc("|a| clip of IDM [m/s^2]"),
      KeySpec::real("stanley.gain", d.stanley.gain).at_least(0).doc("k [1/s]"),
      KeySpec::real("stanley.max_steering", d.stanley.max_steering)
          .above(0)
          .doc("Stanley's steering clip [rad]"),
  };
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  ControllerOptions o;
  o.controller = s.string("controller") == "pid" ? Controller::kPid : Controller::kIdmStanley;
  o.target_speed = s.real("target_speed");
  o.lane_follower.tau_acceleration = s.real("pid.tau_acceleration");
  o.lane_follower.tau_lateral = s.real("pid.tau_lateral");
  o.lane_follower.tau_heading = s.real("pid.tau_heading");
  o.lane_follower.tau_pursuit = s.real("pid.tau_pursuit");
  o.idm.comfort_acc_max = s.real("idm.comfort_acc_max");
  o.idm.comfort_acc_min = s.real("idm.comfort_acc_min");
  o.idm.distance_wanted = s.real("idm.distance_wanted");
  o.idm.time_wanted = s.real("idm.time_wanted");
  o.idm.delta = s.real("idm.delta");
  o.idm.acc_max = s.real("idm.acc_max");
  o.stanley.gain = s.real("stanley.gain");
  o.stanley.max_steering = s.real("stanley.max_steering");
  return std::make_unique<RulePolicy>(o);
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kPolicy,
                                  "rule",
                                  "1.0.0",
                                  "rule-based control: highway-env PID or IDM + Stanley",
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::rule

MTHRL_PLUGIN(mthrl::rule::describe)
