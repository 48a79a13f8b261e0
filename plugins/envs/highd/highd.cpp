// The `highd` env plugin: descriptor, declared keys and factory.

#include <memory>

#include "highd_config.hpp"
#include "highd_environment.hpp"
#include "mthrl/plugin.hpp"

namespace {

const mthrl::PluginDescriptor& describe() {
  static const mthrl::PluginDescriptor descriptor = [] {
    mthrl::PluginDescriptor d;
    d.kind = mthrl::PluginKind::kEnv;
    d.name = "highd";
    d.version = "1.0.0";
    d.summary = "highD recordings replayed around an RL ego (the paper's Table III)";
    d.keys = highd::highd_keys().specs();
    d.create = [](const mthrl::Settings& settings) -> std::unique_ptr<mthrl::PluginObject> {
      return std::make_unique<highd::HighdEnvironment>(highd::read_highd_config(settings));
    };
    return d;
  }();
  return descriptor;
}

}  // namespace

MTHRL_PLUGIN(describe)
