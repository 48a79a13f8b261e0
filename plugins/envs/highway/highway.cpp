// The `highway` env plugin: descriptor, declared keys, factory and the highway-replay command.

#include <memory>

#include "env_config.hpp"
#include "environment.hpp"
#include "export_highd.hpp"
#include "mthrl/plugin.hpp"
#include "replay.hpp"

namespace {

const mthrl::PluginDescriptor& describe() {
  static const mthrl::PluginDescriptor descriptor = [] {
    mthrl::PluginDescriptor d;
    d.kind = mthrl::PluginKind::kEnv;
    d.name = "highway";
    d.version = "1.0.0";
    d.summary =
        "Highway-Env-equivalent multi-lane highway (highway-env 1.12.1 parity, paper scenario)";
    d.keys = highway::highway_keys().specs();
    d.create = [](const mthrl::Settings& settings) -> std::unique_ptr<mthrl::PluginObject> {
      return std::make_unique<highway::HighwayEnvironment>(highway::read_highway_config(settings));
    };
    d.commands.push_back({"highway-replay",
                          "replay a highway-env *_init.csv under scripted ContinuousAction "
                          "actions and write the reference trajectory formats",
                          highway::replay_command});
    d.commands.push_back({"export-highd",
                          "write episodes of the simulator as a highD-format recording (synthetic "
                          "data for the highd env)",
                          highway::export_highd_command});
    return d;
  }();
  return descriptor;
}

}  // namespace

MTHRL_PLUGIN(describe)
