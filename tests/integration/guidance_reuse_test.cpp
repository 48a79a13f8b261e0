// The calls a runner makes in its loop (guidance.hpp): action_space_into() and build_into() over
// objects that held something else give what action_space() and build() give, and
// update_and_encode() gives what update() then encode() give, for every guidance plugin.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "mthrl/config/schema.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl {
namespace {

const Registry& registry() {
  static const std::unique_ptr<Registry> r = [] {
    auto reg = std::make_unique<Registry>(
        Registry::Options{.plugin_dirs = {MTHRL_BINARY_DIR "/lib/mthrl/plugins"},
                          .use_environment = false,
                          .use_default_dir = false});
    for (const char* file : {"mthrl_guidance_hybrid_quintic.so", "mthrl_guidance_discrete.so",
                             "mthrl_guidance_continuous.so"}) {
      reg->load(reg->search_path().front() / file);
    }
    return reg;
  }();
  return *r;
}

struct Case {
  std::string plugin;
  std::string yaml;
  std::string name;  // of the test instance
};

std::shared_ptr<Guidance> make(const Case& c) {
  return registry().create<Guidance>(
      c.plugin,
      make_settings(*registry().find(PluginKind::kGuidance, c.plugin).descriptor, c.yaml));
}

// Three 4 m lanes, the ego in the middle one at `speed`, slightly off-centre and turned.
testing::StraightRoadScene scene_at(double x, double speed) {
  testing::StraightRoadScene scene(3, 4.0);
  scene.ego_state().x = x;
  scene.ego_state().y = 4.3;
  scene.ego_state().heading = 0.03;
  scene.ego_state().speed = speed;
  scene.refresh_lanes();
  return scene;
}

// The lane change to the right ("right", "right/keep"; continuous's only option) at mid-range
// parameters.
HighAction lane_change(const Guidance& g, const DrivingScene& scene) {
  const HighActionSpace space = g.action_space(scene);
  HighAction a{0, {}};
  for (std::size_t k = 0; k < space.options.size(); ++k) {
    if (space.options[k].name == "right" || space.options[k].name == "right/keep") {
      a.option = static_cast<int>(k);
    }
  }
  const Bounds& o = space.options[a.option].params;
  for (std::size_t i = 0; i < o.low.size(); ++i) a.params.push_back(0.5 * (o.low[i] + o.high[i]));
  return a;
}

void expect_same(const PathPoint& a, const PathPoint& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.heading, b.heading);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.time, b.time);
}

void expect_same(const MotionGuidance& a, const MotionGuidance& b) {
  EXPECT_EQ(a.action.option, b.action.option);
  EXPECT_EQ(a.action.params, b.action.params);
  EXPECT_EQ(a.observed.option, b.observed.option);
  EXPECT_EQ(a.observed.params, b.observed.params);
  EXPECT_EQ(a.target_lane, b.target_lane);
  expect_same(a.target, b.target);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t j = 0; j < a.points.size(); ++j) expect_same(a.points[j], b.points[j]);
  EXPECT_EQ(a.frame.lane, b.frame.lane);
  EXPECT_EQ(a.frame.s, b.frame.s);
  EXPECT_EQ(a.frame.r, b.frame.r);
  EXPECT_EQ(a.frame.time, b.frame.time);
}

class GuidanceReuse : public ::testing::TestWithParam<Case> {};

TEST_P(GuidanceReuse, BuildIntoAnUsedGuidanceEqualsAFreshBuild) {
  const auto g = make(GetParam());
  const testing::StraightRoadScene scene = scene_at(100, 25);
  const MotionGuidance fresh = g->build(lane_change(*g, scene), scene);

  // The slot held a guidance of another state, updated until most points were dropped.
  testing::StraightRoadScene other = scene_at(10, 12);
  MotionGuidance reused = g->build(lane_change(*g, other), other);
  other.ego_state().x += 60;
  other.set_time(2.0);
  g->update(reused, other);
  ASSERT_LT(reused.points.size(), fresh.points.size());
  g->build_into(lane_change(*g, scene), scene, reused);
  expect_same(reused, fresh);
}

TEST_P(GuidanceReuse, ActionSpaceIntoAnUsedSpaceEqualsAFreshOne) {
  const auto g = make(GetParam());
  const testing::StraightRoadScene scene = scene_at(100, 25);
  const HighActionSpace fresh = g->action_space(scene);
  // Another plugin's space at another speed: other option count, names and bounds.
  for (const Case& other :
       {Case{"discrete", "{speed_options: true}", ""}, Case{"continuous", "{}", ""}}) {
    HighActionSpace reused = make(other)->action_space(scene_at(0, 3));
    g->action_space_into(scene, reused);
    ASSERT_EQ(reused.options.size(), fresh.options.size());
    for (std::size_t k = 0; k < fresh.options.size(); ++k) {
      EXPECT_EQ(reused.options[k].name, fresh.options[k].name);
      EXPECT_EQ(reused.options[k].params.low, fresh.options[k].params.low);
      EXPECT_EQ(reused.options[k].params.high, fresh.options[k].params.high);
    }
  }
}

// Random ego motions forwards and towards the right lane: points are dropped and (with more than
// one option) the observed option is relabelled on the way; both paths must agree bit for bit
// all along.
TEST_P(GuidanceReuse, UpdateAndEncodeEqualsUpdateThenEncode) {
  const auto g = make(GetParam());
  const bool one_option = GetParam().plugin == "continuous";
  rl::Rng rng(5);
  bool dropped = false, relabelled = false;
  for (int trial = 0; trial < 20; ++trial) {
    testing::StraightRoadScene scene = scene_at(100, 25);
    MotionGuidance separate = g->build(lane_change(*g, scene), scene);
    MotionGuidance fused = separate;
    std::vector<float> z_separate(g->encoding_size()), z_fused(g->encoding_size());
    for (int step = 1; step <= 15; ++step) {
      scene.ego_state().x += rng.uniform(0.5, 4.0);
      scene.ego_state().y += rng.uniform(0.0, 0.45);
      scene.ego_state().heading = rng.uniform(-0.05, 0.05);
      scene.set_time(0.1 * step);
      scene.refresh_lanes();
      g->update(separate, scene);
      g->encode(separate, z_separate);
      g->update_and_encode(fused, scene, z_fused);
      expect_same(fused, separate);
      EXPECT_EQ(z_fused, z_separate) << "trial " << trial << " step " << step;
      dropped |= separate.points.size() < 21;
      relabelled |= separate.observed.option != separate.action.option;
    }
  }
  EXPECT_TRUE(dropped);
  EXPECT_EQ(relabelled, !one_option);
}

TEST_P(GuidanceReuse, UpdateAndEncodeChecksTheOutputSize) {
  const auto g = make(GetParam());
  const testing::StraightRoadScene scene = scene_at(100, 25);
  MotionGuidance m = g->build(lane_change(*g, scene), scene);
  std::vector<float> wrong(g->encoding_size() - 1);
  EXPECT_THROW(g->update_and_encode(m, scene, wrong), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Plugins, GuidanceReuse,
                         ::testing::Values(Case{"hybrid_quintic", "{}", "hybrid_quintic"},
                                           Case{"discrete", "{}", "discrete"},
                                           Case{"discrete", "{speed_options: true}", "discrete9"},
                                           Case{"continuous", "{}", "continuous"}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

// A plugin that does not override update_and_encode() gets update(), then encode().
class RecordingGuidance final : public Guidance {
 public:
  mutable std::string calls;
  void action_space_into(const DrivingScene&, HighActionSpace&) const override {}
  void build_into(const HighAction&, const DrivingScene&, MotionGuidance&) const override {}
  void inverse_into(const MotionGuidance&, const DrivingScene&, HighAction& out) const override {
    out = {};
  }
  void update(MotionGuidance&, const DrivingScene&) const override { calls += "update "; }
  std::size_t encoding_size() const override { return 1; }
  void encode(const MotionGuidance&, std::span<float> out) const override {
    calls += "encode(" + std::to_string(out.size()) + ")";
  }
};

TEST(GuidanceReuseDefault, UpdateAndEncodeCallsUpdateThenEncode) {
  const RecordingGuidance g;
  const testing::StraightRoadScene scene = scene_at(0, 10);
  MotionGuidance m;
  std::vector<float> z(3);
  g.update_and_encode(m, scene, z);
  EXPECT_EQ(g.calls, "update encode(3)");
}

}  // namespace
}  // namespace mthrl
