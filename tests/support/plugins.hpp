#pragma once
// Loading the build's plugins in a test, and making their objects from inline YAML settings.

#include <initializer_list>
#include <memory>
#include <string>

#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"

namespace mthrl::testing {

// A registry of only the named plugin files of this build (e.g. "mthrl_env_highway.so"), so
// that an unfinished plugin elsewhere in the build directory cannot fail the test.
inline std::unique_ptr<Registry> load_plugins(std::initializer_list<const char*> files) {
  auto registry = std::make_unique<Registry>(
      Registry::Options{.plugin_dirs = {MTHRL_BINARY_DIR "/lib/mthrl/plugins"},
                        .use_environment = false,
                        .use_default_dir = false});
  for (const char* file : files) registry->load(registry->search_path().front() / file);
  return registry;
}

// An object of plugin `name` with the settings of the YAML map `yaml` ("{}": the defaults).
template <class T>
std::shared_ptr<T> make(const Registry& registry, const std::string& name,
                        const std::string& yaml) {
  return registry.create<T>(name,
                            make_settings(*registry.find(kind_of<T>(), name).descriptor, yaml));
}

}  // namespace mthrl::testing
