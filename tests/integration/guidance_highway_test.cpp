// Stanley tracks a hybrid_quintic lane change in the highway simulator: both plugins are loaded
// through the Registry, as the runner will load them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "mthrl/config/schema.hpp"
#include "mthrl/driving/scene_controllers.hpp"
#include "mthrl/driving/stanley.hpp"
#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/registry.hpp"
#include "support/plugins.hpp"

namespace mthrl {
namespace {

std::unique_ptr<Registry> load_plugins() {
  return testing::load_plugins({"mthrl_env_highway.so", "mthrl_guidance_hybrid_quintic.so"});
}

// Lateral offset of (x, y) of `frame` from the polyline through `points` (x ascending).
double lateral_deviation(const std::vector<PathPoint>& points, double x, double y) {
  const auto next = std::upper_bound(points.begin(), points.end(), x,
                                     [](double v, const PathPoint& p) { return v < p.x; });
  if (next == points.begin() || next == points.end()) return INFINITY;
  const PathPoint& a = *(next - 1);
  const PathPoint& b = *next;
  return y - (a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x));
}

TEST(GuidanceHighway, StanleyTracksAHybridLaneChange) {
  const auto registry = load_plugins();
  const auto env = testing::make<Env>(*registry, "highway", "{}");
  const auto guidance = testing::make<Guidance>(*registry, "hybrid_quintic", "{}");
  env->reset(7);
  const DrivingScene& scene = env->scene();
  const int start_lane = scene.ego().lane;
  const int option = start_lane + 1 < scene.lane_count() ? 2 : 0;  // right if there is a lane
  const HighActionSpace space = guidance->action_space(scene);
  const double distance =
      0.5 * (space.options[option].params.low[0] + space.options[option].params.high[0]);
  MotionGuidance g = guidance->build({option, {distance}}, scene);
  const MotionGuidance planned = g;
  ASSERT_NE(g.target_lane, start_lane);

  double worst = 0;
  int relabel_step = -1;
  const int steps = 100;  // 10 s of 0.1 s control steps
  for (int step = 0; step < steps; ++step) {
    guidance->update(g, scene);
    const driving::StanleyCommand c = driving::stanley(g, scene);
    const double a = std::clamp(driving::idm_ego_acceleration(scene, 25.0), -3.0, 3.0);
    const std::vector<double> action = {c.steering, a};
    const StepResult r = env->step(action);
    ASSERT_FALSE(r.terminated) << "step " << step;

    const VehicleState& ego = scene.ego();
    const Frenet f = scene.to_frenet(planned.frame.lane, ego.x, ego.y);
    const double x = f.s - planned.frame.s, y = f.r - planned.frame.r;
    // Past the sampled points the path is the target-lane centre.
    const double deviation = x < planned.points.back().x ? lateral_deviation(planned.points, x, y)
                                                         : y - planned.target.y;
    worst = std::max(worst, std::abs(deviation));
    if (relabel_step < 0 && ego.lane == g.target_lane) relabel_step = step;
  }
  guidance->update(g, scene);
  RecordProperty("max_cross_track_error_m", std::to_string(worst));
  RecordProperty("lane_reached_at_step", relabel_step);
  EXPECT_LT(worst, 0.2);
  EXPECT_EQ(scene.ego().lane, planned.target_lane);
  EXPECT_NEAR(scene.ego_centre_offset(), 0.0, 0.1);
  EXPECT_GT(relabel_step, 0);
  EXPECT_EQ(g.observed.option, 1);  // keep, once in the target lane
  EXPECT_EQ(g.action.option, option);
}

}  // namespace
}  // namespace mthrl
