#pragma once
// ApfSafety: the paper's hierarchical safety mechanism (Sec. III-C, IV-B) behind the Safety
// interface (mthrl/safety.hpp). Every part reads one risk severity, K of Eq. 21 (risk_field.hpp),
// against one threshold K_th, weighted by eta:
//
//   correct_high  (Eq. 8-9)  eta K^h(G_t) >= K_th: the best option by Q^h among those whose
//                            noise-free guidance is safe, else the least risky one;
//   correct_low   (Eq. 10)   eta K^l >= K_th: the best of M actions on the segment from a^l to
//                            the IDM + Stanley prior, by Q^l (the prior itself without a Q^l);
//   assess        (Eq. 12)   C = eta K^l >= K_th while the high correction is inactive, and the
//                            R_s term -5 (K^h + K^l) of Eq. 20.
//
// eta ramps linearly from eta.initial to eta.final over the first eta.ramp of the training
// episodes and holds eta.final in evaluation (the prototype: 0 -> 0.9 over 80%). Each part has
// its own switch, so that ablations are configs.

#include <cstdint>
#include <vector>

#include "mthrl/driving/idm.hpp"
#include "mthrl/driving/stanley.hpp"
#include "mthrl/rl/state_io.hpp"
#include "mthrl/safety.hpp"
#include "risk_field.hpp"

namespace mthrl::apf {

struct EtaSchedule {
  double initial = 0.0;
  double final = 0.9;
  double ramp = 0.8;  // share of the training episodes over which eta ramps, in [0, 1]

  // eta before training episode `episode` of `budget`; `final` once the ramp is over, for a
  // budget of 0 and in evaluation.
  double at(std::int64_t episode, std::int64_t budget) const;
};

struct PriorOptions {
  double target_speed = 18.0;  // IDM's desired speed v0: the paper's v* [m/s]
  driving::IdmParams idm;
  driving::StanleyOptions stanley;
};

struct ApfOptions {
  double threshold = 0.35;  // K_th, on K of Eq. 21 (a weighted mean in [0, 1)); calibrated
  EtaSchedule eta;
  RiskOptions risk;
  PriorOptions prior;
  int samples = 11;        // M: actions on the segment [a^l, a^{l,r}], both ends included
  double risk_weight = 5;  // the 5 of R_s = -10 f_v - 5 (K^h + K^l)
  bool high_correction = true;
  bool low_correction = true;
  bool termination = true;
  bool risk_reward = true;
};

class ApfSafety : public Safety {
 public:
  explicit ApfSafety(const ApfOptions& options) : options_(options) {}

  // Throws std::invalid_argument for an action without the steering or acceleration index.
  void setup(const SafetySetup& setup) override;
  void begin_episode(std::int64_t episode, ActMode mode) override;

  void risk_into(const MotionGuidance& guidance, const DrivingScene& scene,
                 RiskReport& out) const override;
  void correct_high(const HighCorrectionInput& in, HighCorrection& out) override;
  bool correct_low(const LowCorrectionInput& in, std::span<double> action) override;
  SafetyAssessment assess(const DrivingScene& scene, const MotionGuidance* guidance,
                          bool high_correction_active) override;

  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;
  void visit_state(rl::StateVisitor& v);

  double eta() const { return eta_; }
  const ApfOptions& options() const { return options_; }

 private:
  // K of `guidance` on `scene`, whose neighbours_ are gathered already unless they are on
  // another lane than the guidance's frame.
  double severity_on(const MotionGuidance& guidance, const DrivingScene& scene);
  bool risky(double k) const { return eta_ * k >= options_.threshold; }

  ApfOptions options_;
  SafetySetup setup_;
  double eta_ = 0;
  double risk_high_ = 0;  // K^h of the guidance being driven
  Neighbours neighbours_;

  // Scratch: the candidates of the high correction and the segment of the low one.
  std::vector<HighAction> candidates_;
  MotionGuidance candidate_guidance_;
  std::vector<double> segment_, values_;
};

// The plugin's descriptor (apf.cpp).
const PluginDescriptor& describe();

}  // namespace mthrl::apf
