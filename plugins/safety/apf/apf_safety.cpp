#include "apf_safety.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "mthrl/driving/math.hpp"
#include "mthrl/driving/scene_controllers.hpp"

namespace mthrl::apf {

double EtaSchedule::at(std::int64_t episode, std::int64_t budget) const {
  const double length = ramp * static_cast<double>(budget);
  if (budget <= 0 || static_cast<double>(episode) >= length) return final;
  return initial + (final - initial) * static_cast<double>(episode) / length;
}

void ApfSafety::setup(const SafetySetup& setup) {
  const std::size_t n = setup.action.size();
  if (setup.steering_index >= n || setup.acceleration_index >= n) {
    throw std::invalid_argument("apf: the low-level action has " + std::to_string(n) +
                                " values; the steering or acceleration index is outside it");
  }
  setup_ = setup;
  eta_ = options_.eta.at(0, setup.training_episodes);
}

void ApfSafety::begin_episode(std::int64_t episode, ActMode mode) {
  eta_ = mode == ActMode::kExplore ? options_.eta.at(episode, setup_.training_episodes)
                                   : options_.eta.final;
  risk_high_ = 0;
}

void ApfSafety::risk_into(const MotionGuidance& guidance, const DrivingScene& scene,
                          RiskReport& out) const {
  Neighbours neighbours;
  gather_neighbours(scene, guidance.frame.lane, options_.risk, neighbours);
  out.point_risk.resize(guidance.points.size());
  out.severity = severity(guidance, neighbours, options_.risk, out.point_risk, &out.worst_vehicle);
}

double ApfSafety::severity_on(const MotionGuidance& guidance, const DrivingScene& scene) {
  if (neighbours_.lane != guidance.frame.lane) {
    gather_neighbours(scene, guidance.frame.lane, options_.risk, neighbours_);
  }
  return severity(guidance, neighbours_, options_.risk);
}

void ApfSafety::correct_high(const HighCorrectionInput& in, HighCorrection& out) {
  gather_neighbours(in.scene, in.guidance.frame.lane, options_.risk, neighbours_);
  risk_high_ = severity_on(in.guidance, in.scene);
  out.active = options_.high_correction && risky(risk_high_);
  if (!out.active) return;

  // Eq. 9: H^[s], the options whose noise-free guidance is safe; Eq. 8: the best of them by Q^h,
  // or the least risky option when none is safe (or the policy gives no Q).
  // mu^h of every option; a policy without them (dqn has no parameters, td3 as a continuous
  // high level one option) gives the values of its output.
  const PolicyOutput& s = in.selected;
  const std::vector<double>& values = !s.mean_params.empty() ? s.mean_params
                                      : !s.params.empty()    ? s.params
                                                             : s.continuous;
  const int options = static_cast<int>(in.space.options.size());
  candidates_.resize(static_cast<std::size_t>(options));
  const bool has_q = s.q_values.size() == static_cast<std::size_t>(options);
  int best_safe = -1, least_risky = 0;
  double best_q = -std::numeric_limits<double>::infinity();
  double least_risk = std::numeric_limits<double>::infinity(), chosen_risk = 0;
  for (int o = 0; o < options; ++o) {
    HighAction& candidate = candidates_[static_cast<std::size_t>(o)];
    in.to_action(o, values, candidate);
    in.build(candidate, candidate_guidance_);
    const double k = severity_on(candidate_guidance_, in.scene);
    if (k < least_risk) {
      least_risk = k;
      least_risky = o;
    }
    const double q = has_q ? s.q_values[static_cast<std::size_t>(o)] : -k;
    if (!risky(k) && q > best_q) {
      best_q = q;
      best_safe = o;
      chosen_risk = k;
    }
  }
  const int chosen = best_safe >= 0 ? best_safe : least_risky;
  out.action = candidates_[static_cast<std::size_t>(chosen)];
  risk_high_ = best_safe >= 0 ? chosen_risk : least_risk;
}

bool ApfSafety::correct_low(const LowCorrectionInput& in, std::span<double> action) {
  if (!options_.low_correction || in.guidance == nullptr) return false;
  gather_neighbours(in.scene, in.guidance->frame.lane, options_.risk, neighbours_);
  if (!risky(severity_on(*in.guidance, in.scene))) return false;

  // a^{l,r}: IDM for the acceleration, Stanley on the guidance for the steering, in the bounds.
  const std::size_t n = action.size();
  const Bounds& bounds = setup_.action;
  if (n != bounds.size()) {
    throw std::invalid_argument("apf: the low-level action has " + std::to_string(n) +
                                " values, its bounds " + std::to_string(bounds.size()));
  }
  std::vector<double>& segment = segment_;
  segment.resize(n * static_cast<std::size_t>(options_.samples));
  std::span<double> prior(segment.data() + n * (options_.samples - 1), n);
  std::copy(action.begin(), action.end(), prior.begin());
  const PriorOptions& p = options_.prior;
  prior[setup_.acceleration_index] = driving::idm_ego_acceleration(in.scene, p.target_speed, p.idm);
  prior[setup_.steering_index] = driving::stanley(*in.guidance, in.scene, p.stanley).steering;
  for (std::size_t i = 0; i < n; ++i) {
    prior[i] = driving::clip(prior[i], bounds.low[i], bounds.high[i]);
  }
  if (in.action_value == nullptr) {
    std::copy(prior.begin(), prior.end(), action.begin());
    return true;
  }

  // Eq. 10: the best of M points a^l + m / (M - 1) (a^{l,r} - a^l), m = 0..M-1, by Q^l; the
  // first of equal values, so that a tie keeps a^l.
  const int m_last = options_.samples - 1;
  for (int m = 0; m < m_last; ++m) {
    const double f = static_cast<double>(m) / m_last;
    for (std::size_t i = 0; i < n; ++i) {
      segment[m * n + i] = action[i] + f * (prior[i] - action[i]);
    }
  }
  values_.resize(static_cast<std::size_t>(options_.samples));
  in.action_value->action_values(in.z, segment, values_);
  const auto best = std::max_element(values_.begin(), values_.end()) - values_.begin();
  std::copy_n(segment.begin() + best * static_cast<std::ptrdiff_t>(n), n, action.begin());
  return true;
}

SafetyAssessment ApfSafety::assess(const DrivingScene& scene, const MotionGuidance* guidance,
                                   bool high_correction_active) {
  SafetyAssessment a{.risk_high = risk_high_};
  if (guidance != nullptr) {
    gather_neighbours(scene, guidance->frame.lane, options_.risk, neighbours_);
    a.risk_low = severity_on(*guidance, scene);
  }
  a.terminate = options_.termination && risky(a.risk_low) && !high_correction_active;
  if (options_.risk_reward) a.reward = -options_.risk_weight * (a.risk_high + a.risk_low);
  return a;
}

void ApfSafety::visit_state(rl::StateVisitor& v) {
  v.real("eta", eta_);
  v.real("risk_high", risk_high_);
}

void ApfSafety::save_state(std::ostream& out) const { rl::write_state(*this, out); }

void ApfSafety::load_state(std::istream& in) { rl::read_state(*this, in, "apf state"); }

}  // namespace mthrl::apf
