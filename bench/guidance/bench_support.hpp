#pragma once
// What the guidance benchmarks share: plugins loaded file by file (so an unfinished plugin
// elsewhere cannot stop a bench), a hand-placed highway scene and a representative action.

#include <filesystem>
#include <memory>
#include <string>

#include "mthrl/config/schema.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl_bench {

// Loads the plugin files one by one, so an unfinished plugin elsewhere cannot stop the bench.
inline mthrl::Registry& registry() {
  static mthrl::Registry* r = [] {
    auto* reg = new mthrl::Registry(mthrl::Registry::Options{
        .plugin_dirs = {}, .use_environment = false, .use_default_dir = false});
    for (const char* name : {"mthrl_guidance_hybrid_quintic.so", "mthrl_guidance_discrete.so",
                             "mthrl_guidance_continuous.so", "mthrl_env_highway.so",
                             "mthrl_policy_td3.so", "mthrl_policy_rule.so"}) {
      const std::filesystem::path file = std::filesystem::path(MTHRL_PLUGIN_DIR) / name;
      if (std::filesystem::exists(file)) reg->load(file);
    }
    return reg;
  }();
  return *r;
}

template <class T>
std::shared_ptr<T> make(mthrl::PluginKind kind, const std::string& name, const std::string& yaml) {
  const mthrl::PluginInfo& info = registry().find(kind, name);
  return registry().create<T>(name, mthrl::make_settings(*info.descriptor, yaml));
}

// The ego in the middle of three lanes, at 25 m/s unless told, with a slight heading.
inline mthrl::testing::StraightRoadScene highway_scene(double speed = 25) {
  mthrl::testing::StraightRoadScene scene(3, 4.0);
  scene.ego_state().x = 100;
  scene.ego_state().y = 4.3;
  scene.ego_state().heading = 0.02;
  scene.ego_state().speed = speed;
  scene.refresh_lanes();
  return scene;
}

// Lane change to the right at mid-range distance (option 2 of every plugin but continuous),
// written over `out` (its storage reused, as a runner reuses its action).
inline void pick_action(const mthrl::HighActionSpace& space, mthrl::HighAction& out) {
  out.option = space.options.size() > 1 ? 2 : 0;
  const mthrl::Bounds& bounds = space.options[out.option].params;
  out.params.resize(bounds.low.size());
  for (std::size_t i = 0; i < bounds.low.size(); ++i) {
    out.params[i] = 0.5 * (bounds.low[i] + bounds.high[i]);
  }
}

inline mthrl::HighAction sample_action(const mthrl::Guidance& g, const mthrl::DrivingScene& scene) {
  mthrl::HighAction a;
  pick_action(g.action_space(scene), a);
  return a;
}

}  // namespace mthrl_bench
