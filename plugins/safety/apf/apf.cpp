// apf: the hierarchical safety mechanism of MTHRL-HS (APF risk, high and low correction,
// safety-aware termination). See README.md.

#include "apf_safety.hpp"
#include "mthrl/driving/controller_keys.hpp"

namespace mthrl::apf {

namespace {

const KeyTable<ApfOptions>& keys() {
  using O = ApfOptions;
  static const KeyTable<O> table = [] {
    KeyTable<O> t = {
        KeySpec::real("threshold", &O::threshold)
            .above(0)
            .doc("K_th: a part acts when eta K >= K_th (K of Eq. 21, in [0, 1))"),
        KeySpec::boolean("high_correction", &O::high_correction)
            .doc("Eq. 8-9: replace a risky guidance by the best safe option"),
        KeySpec::boolean("low_correction", &O::low_correction)
            .doc("Eq. 10: replace a risky step's action on the segment to the IDM + Stanley prior"),
        KeySpec::boolean("termination", &O::termination)
            .doc("Eq. 12: end the segment when K^l is risky while the high correction is inactive"),
        KeySpec::boolean("risk_reward", &O::risk_reward)
            .doc("Eq. 20: add -risk_weight (K^h + K^l) to the low-level reward"),
        KeySpec::real("risk_weight", &O::risk_weight).at_least(0).doc("the 5 of R_s (Eq. 20)"),
        KeySpec::integer("samples", &O::samples)
            .in_range(2, 1000)
            .doc("M: actions on the segment [a^l, a^{l,r}] of Eq. 10, both ends included"),
    };
    t.include("eta", &O::eta,
              KeyTable<EtaSchedule>{
                  KeySpec::real("initial", &EtaSchedule::initial)
                      .at_least(0)
                      .doc("eta at the first training episode"),
                  KeySpec::real("final", &EtaSchedule::final)
                      .at_least(0)
                      .doc("eta after the ramp, and in evaluation"),
                  KeySpec::real("ramp", &EtaSchedule::ramp)
                      .in_range(0, 1)
                      .doc("share of the training episodes over which eta ramps linearly"),
              });
    t.include(
        "risk", &O::risk,
        KeyTable<RiskOptions>{
            KeySpec::real("w1", &RiskOptions::w1)
                .in_range(0, 1)
                .doc("weight of the position term of Eq. 22; w2 = 1 - w1"),
            KeySpec::real("decay", &RiskOptions::decay)
                .at_least(0)
                .doc("K_r of the importance I_j = 1 - exp(K_r (j - g))"),
            KeySpec::real("safe_time", &RiskOptions::safe_time)
                .at_least(0)
                .doc("T_safe of X_s [s]"),
            KeySpec::real("max_deceleration", &RiskOptions::max_deceleration)
                .above(0)
                .doc("a_max of X_s and Y_s [m/s^2]"),
            KeySpec::choice(
                "acceleration_term", &RiskOptions::acceleration_term,
                {{"closing", AccelerationTerm::kClosing}, {"literal", AccelerationTerm::kLiteral}})
                .doc("P_2 of Eq. 22: closing: w2 while the neighbour closes the gap; literal: "
                     "the printed formula (w2 at any distance when not braking)"),
        });
    t.include("prior", &O::prior, [] {
      KeyTable<PriorOptions> p = {
          KeySpec::real("target_speed", &PriorOptions::target_speed)
              .at_least(0)
              .doc("IDM's desired speed [m/s]"),
      };
      p.include("idm", &PriorOptions::idm, driving::idm_keys());
      p.include("stanley", &PriorOptions::stanley, driving::stanley_keys());
      return p;
    }());
    return t;
  }();
  return table;
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kSafety,
                                  "apf",
                                  "1.0.0",
                                  "APF risk, high/low safety correction, safety-aware termination",
                                  keys().specs(),
                                  make_factory<ApfSafety>(keys()),
                                  {}};
  return d;
}

}  // namespace mthrl::apf

MTHRL_PLUGIN(mthrl::apf::describe)
