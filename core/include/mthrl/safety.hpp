#pragma once
// Safety: the interface of safety modules (plugins/safety/*), the hierarchical safety mechanism
// of the paper's Sec. III-C. The runner (runner/runner.hpp) calls it at the three places of
// Algorithm 1 where safety acts, and with no `safety:` section it calls nothing: every place is
// then the identity.
//
//   safety.setup({...});                                   // once
//   safety.begin_episode(episode, mode);                   // eta's schedule follows the episodes
//   per decision   (line 7):  safety.correct_high(in, out)  // Eq. 8-9
//   per step       (line 10): safety.correct_low(in, a)     // Eq. 10, a corrected in place
//   after the step (line 13): safety.assess(scene, G, active) -> C (Eq. 12), the K terms of R_s
//
// The module owns its schedule of eta (the paper: 0 -> 0.9 over the first 80% of training) and
// its threshold K_th, so that every key has one home.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <span>
#include <vector>

#include "mthrl/action_value.hpp"
#include "mthrl/bounds.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/plugin.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/scene.hpp"

namespace mthrl {

struct SafetySetup {
  double control_period = 0.1;         // T_l [s]
  std::int64_t training_episodes = 0;  // the run's budget (runner.episodes)
  std::uint64_t seed = 0;              // for any random stream of the module
  Bounds action;                       // the env's low-level action (EnvSpec::action)
  std::size_t steering_index = 0;      // where steering [rad] and acceleration [m/s^2] are in it
  std::size_t acceleration_index = 1;
};

// What the high-level correction sees (Algorithm 1, line 7).
struct HighCorrectionInput {
  const DrivingScene& scene;
  // The high level's output: the selected option and parameters (exploration noise included),
  // Q of every option and the noise-free parameters mu^h of every option (PolicyOutput).
  const PolicyOutput& selected;
  const HighActionSpace& space;    // the bounds at this state
  const MotionGuidance& guidance;  // G_t, built from the selected action
  // The physical action of option k with the policy's normalised parameters `values` (all
  // options' blocks, as PolicyOutput::mean_params), at this state's bounds.
  std::function<void(int option, std::span<const double> values, HighAction& out)> to_action;
  // Psi on the current scene: the guidance of any action.
  std::function<void(const HighAction& action, MotionGuidance& out)> build;
};

struct HighCorrection {
  // eta K^h(G_t) >= K_th: the action below replaces the selected one. When false, the selected
  // action passes unchanged, exploration noise included, and the correction counts as inactive
  // for the termination C.
  bool active = false;
  HighAction action;  // (o^[s], a^[s]) in physical units, when active
};

// What the low-level correction sees (Algorithm 1, line 10).
struct LowCorrectionInput {
  const DrivingScene& scene;
  std::span<const float> z{};                // the low level's state (s, G_u)
  const MotionGuidance* guidance = nullptr;  // G_u; null for a method without guidance
  ActionValueQuery* action_value = nullptr;  // Q^l(z, .), when the low level has one
};

// After each low-level step (Algorithm 1, line 13).
struct SafetyAssessment {
  bool terminate = false;  // C (Eq. 12): eta K^l >= K_th while the high correction was inactive
  double risk_high = 0;    // K^h of the executed guidance
  double risk_low = 0;     // K^l
  double reward = 0;       // the K terms of R_s (Eq. 20), added to the low-level reward
};

// The risk severity of one guidance on one scene (Eq. 21), and where it comes from.
struct RiskReport {
  double severity = 0;  // K, in [0, 1): the mean of point_risk
  // Per path point j (in the guidance's order): I_j max_k rho_j^k, the summands of Eq. 21.
  std::vector<double> point_risk;
  // The id (VehicleState::id) of the neighbour that contributes most to K; -1 when K is 0.
  int worst_vehicle = -1;
};

class MTHRL_API Safety : public PluginObject {
 public:
  ~Safety() override;

  virtual void setup(const SafetySetup& setup);
  // Before each episode: `episode` is the number of training episodes done (eta's schedule);
  // kGreedy for validation and test episodes.
  virtual void begin_episode(std::int64_t episode, ActMode mode);

  // K of `guidance` (up to date on `scene`) against the scene's vehicles, written over `out`,
  // reusing its storage.
  virtual void risk_into(const MotionGuidance& guidance, const DrivingScene& scene,
                         RiskReport& out) const = 0;
  // risk_into() into a fresh report.
  RiskReport risk(const MotionGuidance& guidance, const DrivingScene& scene) const;
  virtual void correct_high(const HighCorrectionInput& in, HighCorrection& out) = 0;
  // Corrects the selected low-level action (physical units) in place; returns whether it
  // replaced it (eta K^l >= K_th).
  virtual bool correct_low(const LowCorrectionInput& in, std::span<double> action) = 0;
  virtual SafetyAssessment assess(const DrivingScene& scene, const MotionGuidance* guidance,
                                  bool high_correction_active) = 0;

  // The module's training state (eta's schedule position, any learned part), for resume. The
  // defaults write and read nothing.
  virtual void save_state(std::ostream& out) const;
  virtual void load_state(std::istream& in);
};

}  // namespace mthrl
