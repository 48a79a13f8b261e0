#include "apf_safety.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "mthrl/config/schema.hpp"
#include "mthrl/driving/scene_controllers.hpp"
#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::apf {
namespace {

constexpr double kMaxSteer = std::numbers::pi / 6;

std::unique_ptr<ApfSafety> make(const std::string& yaml, std::int64_t training_episodes = 100) {
  std::unique_ptr<PluginObject> object = describe().create(make_settings(describe(), yaml));
  std::unique_ptr<ApfSafety> safety(&dynamic_cast<ApfSafety&>(*object));
  object.release();
  safety->setup(
      {.training_episodes = training_episodes, .action = {{-kMaxSteer, -3.0}, {kMaxSteer, 3.0}}});
  return safety;
}

std::string with_threshold(double threshold, const std::string& rest = "") {
  return "{threshold: " + std::to_string(threshold) + (rest.empty() ? "" : ", " + rest) + "}";
}

// A 3-lane road of 4 m lanes; the ego in lane 1 at x = 0, 20 m/s; a stopped car 50 m ahead.
testing::StraightRoadScene stopped_car_ahead() {
  testing::StraightRoadScene scene(3, 4.0);
  scene.ego_state() = {.id = 0, .x = 0, .y = 4, .speed = 20};
  scene.add_vehicle({.id = 5, .x = 50, .y = 4, .speed = 0});
  scene.refresh_lanes();
  return scene;
}

// Psi of the test: option o in {0, 1, 2} moves to lane ego + o - 1 over the first `distance`
// metres (a smoothstep), 21 points 0.2 s apart at the ego's speed.
void build(const HighAction& a, const DrivingScene& scene, MotionGuidance& out) {
  const VehicleState& ego = scene.ego();
  out.action = a;
  out.target_lane = ego.lane + a.option - 1;
  out.frame = {.lane = ego.lane, .s = ego.x, .r = 0, .time = scene.time()};
  out.points.clear();
  const double offset = 4.0 * (a.option - 1), distance = a.params.at(0);
  for (int j = 0; j < 21; ++j) {
    const double x = ego.speed * 0.2 * j, u = std::min(1.0, x / distance);
    out.points.push_back({.x = x, .y = offset * u * u * (3 - 2 * u), .time = 0.2 * j});
  }
}

double risk_of(const ApfSafety& safety, int option, const DrivingScene& scene) {
  MotionGuidance g;
  build({option, {40.0}}, scene, g);
  return safety.risk(g, scene).severity;
}

// The high level's output: `selected` with parameters 40 m for every option, and Q.
PolicyOutput high_output(int selected, std::vector<double> q) {
  PolicyOutput out;
  out.option = selected;
  out.params = {40.0, 40.0, 40.0};
  out.mean_params = out.params;
  out.q_values = std::move(q);
  return out;
}

HighCorrection correct(ApfSafety& safety, const DrivingScene& scene, const PolicyOutput& high) {
  HighActionSpace space;
  space.options.resize(3);
  MotionGuidance selected;
  build({high.option, {high.params[static_cast<std::size_t>(high.option)]}}, scene, selected);
  HighCorrection out;
  safety.correct_high(
      {.scene = scene,
       .selected = high,
       .space = space,
       .guidance = selected,
       .to_action =
           [](int o, std::span<const double> v, HighAction& a) {
             a = {o, {v[static_cast<std::size_t>(o)]}};
           },
       .build = [&](const HighAction& a, MotionGuidance& g) { build(a, scene, g); }},
      out);
  return out;
}

TEST(ApfSafety, TheHighCorrectionLeavesTheLaneOfAStoppedCarForTheLaneQPrefers) {
  const auto scene = stopped_car_ahead();
  auto probe = make("{}");
  const double keep = risk_of(*probe, 1, scene), left = risk_of(*probe, 0, scene),
               right = risk_of(*probe, 2, scene);
  ASSERT_GT(keep, 2 * std::max(left, right));
  // eta = 0.9 in evaluation; K_th between the lane changes' risk and keeping the lane's.
  const double threshold = 0.9 * (keep + std::max(left, right)) / 2;
  auto safety = make(with_threshold(threshold));
  safety->begin_episode(0, ActMode::kGreedy);

  HighCorrection c = correct(*safety, scene, high_output(1, {2.0, 3.0, 1.0}));
  EXPECT_TRUE(c.active);
  EXPECT_EQ(c.action.option, 0);  // the best safe option by Q
  EXPECT_EQ(c.action.params, std::vector<double>{40.0});
  EXPECT_DOUBLE_EQ(safety->assess(scene, nullptr, true).risk_high, left);

  c = correct(*safety, scene, high_output(1, {1.0, 3.0, 2.0}));
  EXPECT_EQ(c.action.option, 2);
  EXPECT_DOUBLE_EQ(safety->assess(scene, nullptr, true).risk_high, right);

  // A safe selection passes unchanged.
  c = correct(*safety, scene, high_output(0, {1.0, 3.0, 2.0}));
  EXPECT_FALSE(c.active);
  EXPECT_DOUBLE_EQ(safety->assess(scene, nullptr, false).risk_high, left);
}

TEST(ApfSafety, WithNoSafeOptionTheHighCorrectionTakesTheLeastRisky) {
  const auto scene = stopped_car_ahead();
  auto probe = make("{}");
  const double left = risk_of(*probe, 0, scene), right = risk_of(*probe, 2, scene);
  auto safety = make(with_threshold(0.9 * std::min(left, right) / 2));
  safety->begin_episode(0, ActMode::kGreedy);
  const HighCorrection c = correct(*safety, scene, high_output(1, {1.0, 3.0, 2.0}));
  EXPECT_TRUE(c.active);
  EXPECT_EQ(c.action.option, left <= right ? 0 : 2);  // the first of equal risks
}

TEST(ApfSafety, TheHighCorrectionWaitsForEtaAndItsSwitch) {
  const auto scene = stopped_car_ahead();
  auto safety = make(with_threshold(1e-6));
  safety->begin_episode(0, ActMode::kExplore);  // eta = 0 at the start of training
  EXPECT_FALSE(correct(*safety, scene, high_output(1, {1.0, 3.0, 2.0})).active);
  // K^h is measured all the same, for R_s.
  EXPECT_DOUBLE_EQ(safety->assess(scene, nullptr, false).risk_high, risk_of(*safety, 1, scene));
  auto off = make(with_threshold(1e-6, "high_correction: false"));
  off->begin_episode(0, ActMode::kGreedy);
  EXPECT_FALSE(correct(*off, scene, high_output(1, {1.0, 3.0, 2.0})).active);
}

// Q^l(z, a) = -|a - best|^2, with the number of queries.
class QuadraticValue : public ActionValueQuery {
 public:
  explicit QuadraticValue(std::vector<double> best) : best_(std::move(best)) {}
  void action_values(std::span<const float>, std::span<const double> actions,
                     std::span<double> values) override {
    ++queries;
    const std::size_t n = best_.size();
    for (std::size_t i = 0; i < values.size(); ++i) {
      values[i] = 0;
      for (std::size_t d = 0; d < n; ++d) {
        values[i] -= std::pow(actions[i * n + d] - best_[d], 2);
      }
    }
  }
  int queries = 0;

 private:
  std::vector<double> best_;
};

TEST(ApfSafety, TheLowCorrectionKeepsASafeActionAndTakesTheBestPointOtherwise) {
  const auto risky_scene = stopped_car_ahead();
  testing::StraightRoadScene empty(3, 4.0);
  empty.ego_state() = risky_scene.ego();
  MotionGuidance keep, keep_empty;
  build({1, {40.0}}, risky_scene, keep);
  build({1, {40.0}}, empty, keep_empty);
  auto safety = make(with_threshold(0.9 * risk_of(*make("{}"), 1, risky_scene) / 2));
  safety->begin_episode(0, ActMode::kGreedy);

  const std::vector<double> selected = {0.2, 2.0};
  // The prior: Stanley on the straight path (0 here), IDM braking for the stopped car.
  const double idm = std::clamp(driving::idm_ego_acceleration(risky_scene, 18.0), -3.0, 3.0);
  const double stanley = driving::stanley(keep, risky_scene).steering;
  ASSERT_LT(idm, -1.0);
  // Q^l peaks at the 4th of 11 points, a^l + 0.3 (a^{l,r} - a^l).
  const std::vector<double> best = {0.2 + 0.3 * (stanley - 0.2), 2.0 + 0.3 * (idm - 2.0)};
  QuadraticValue q({best[0] + 0.01, best[1] - 0.02});

  std::vector<double> a = selected;
  EXPECT_FALSE(
      safety->correct_low({.scene = empty, .guidance = &keep_empty, .action_value = &q}, a));
  EXPECT_EQ(a, selected);
  EXPECT_EQ(q.queries, 0);

  EXPECT_TRUE(
      safety->correct_low({.scene = risky_scene, .guidance = &keep, .action_value = &q}, a));
  EXPECT_NEAR(a[0], best[0], 1e-12);
  EXPECT_NEAR(a[1], best[1], 1e-12);
  EXPECT_EQ(q.queries, 1);

  // Without a Q^l the prior itself.
  a = selected;
  EXPECT_TRUE(safety->correct_low({.scene = risky_scene, .guidance = &keep}, a));
  EXPECT_NEAR(a[0], stanley, 1e-12);
  EXPECT_NEAR(a[1], idm, 1e-12);

  auto off = make(with_threshold(1e-6, "low_correction: false"));
  off->begin_episode(0, ActMode::kGreedy);
  a = selected;
  EXPECT_FALSE(off->correct_low({.scene = risky_scene, .guidance = &keep}, a));
  EXPECT_EQ(a, selected);
}

TEST(ApfSafety, TerminationFiresOnlyWhileTheHighCorrectionIsInactive) {
  const auto scene = stopped_car_ahead();
  MotionGuidance keep;
  build({1, {40.0}}, scene, keep);
  const double k = risk_of(*make("{}"), 1, scene);
  auto safety = make(with_threshold(0.9 * k / 2, "high_correction: false"));
  safety->begin_episode(0, ActMode::kGreedy);
  correct(*safety, scene, high_output(1, {1.0, 3.0, 2.0}));

  const SafetyAssessment inactive = safety->assess(scene, &keep, false);
  EXPECT_TRUE(inactive.terminate);
  EXPECT_DOUBLE_EQ(inactive.risk_low, k);
  EXPECT_DOUBLE_EQ(inactive.risk_high, k);
  EXPECT_DOUBLE_EQ(inactive.reward, -5 * (k + k));  // R_s: -5 (K^h + K^l)
  EXPECT_FALSE(safety->assess(scene, &keep, true).terminate);

  auto calm = make(with_threshold(0.9 * k * 2));  // K below the threshold
  calm->begin_episode(0, ActMode::kGreedy);
  EXPECT_FALSE(calm->assess(scene, &keep, false).terminate);

  auto off = make(with_threshold(0.9 * k / 2, "termination: false, risk_reward: false"));
  off->begin_episode(0, ActMode::kGreedy);
  const SafetyAssessment none = off->assess(scene, &keep, false);
  EXPECT_FALSE(none.terminate);
  EXPECT_EQ(none.reward, 0.0);
}

TEST(ApfSafety, EtaRampsOverTheFirstPartOfTrainingAndHoldsInEvaluation) {
  const EtaSchedule eta;  // 0 -> 0.9 over 80%
  EXPECT_EQ(eta.at(0, 100), 0.0);
  EXPECT_NEAR(eta.at(40, 100), 0.45, 1e-15);
  EXPECT_NEAR(eta.at(79, 100), 0.9 * 79 / 80, 1e-15);
  EXPECT_EQ(eta.at(80, 100), 0.9);
  EXPECT_EQ(eta.at(99, 100), 0.9);
  EXPECT_EQ(eta.at(0, 0), 0.9);  // no training: evaluation strength
  EXPECT_EQ((EtaSchedule{.initial = 0.2, .final = 1.0, .ramp = 0}.at(0, 100)), 1.0);

  auto safety = make("{eta: {initial: 0.1, final: 0.5, ramp: 0.5}}", 200);
  safety->begin_episode(50, ActMode::kExplore);
  EXPECT_NEAR(safety->eta(), 0.1 + 0.4 * 50 / 100, 1e-15);
  safety->begin_episode(50, ActMode::kGreedy);
  EXPECT_EQ(safety->eta(), 0.5);
}

std::string state_of(const Safety& s) {
  std::ostringstream out;
  s.save_state(out);
  return out.str();
}

TEST(ApfSafety, SaveAndLoadAreBitExact) {
  const auto scene = stopped_car_ahead();
  auto safety = make("{}");
  safety->begin_episode(37, ActMode::kExplore);
  correct(*safety, scene, high_output(1, {1.0, 3.0, 2.0}));
  const std::string saved = state_of(*safety);

  auto restored = make("{}");
  std::istringstream in(saved);
  restored->load_state(in);
  EXPECT_EQ(state_of(*restored), saved);
  EXPECT_EQ(restored->eta(), safety->eta());
  EXPECT_EQ(restored->assess(scene, nullptr, false).risk_high,
            safety->assess(scene, nullptr, false).risk_high);

  // A damaged stream is refused and changes nothing.
  std::string damaged = saved;
  damaged[damaged.size() / 2] ^= 0x20;
  auto untouched = make("{}");
  const std::string before = state_of(*untouched);
  std::istringstream bad(damaged);
  EXPECT_ANY_THROW(untouched->load_state(bad));
  EXPECT_EQ(state_of(*untouched), before);
}

TEST(ApfSafety, SetupRefusesAnActionWithoutSteeringAndAcceleration) {
  std::unique_ptr<PluginObject> object = describe().create(make_settings(describe(), "{}"));
  auto& safety = dynamic_cast<ApfSafety&>(*object);
  EXPECT_THROW(safety.setup({.action = {{-1.0}, {1.0}}}), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::apf
