#pragma once
// The plugin registry: finds plugin libraries, checks their handshake, and makes objects.
//
//   mthrl::Registry registry(mthrl::Registry::Options{.plugin_dirs = {...}});
//   registry.discover();                                   // throws PluginError on a bad plugin
//   auto env = registry.create<mthrl::Env>("highway", settings);
//
// Discovery order (first found wins only in the sense of reporting: a name found twice is an
// error naming both files):
//   1. Options::plugin_dirs (the host's --plugin-dir, repeatable);
//   2. the MTHRL_PLUGIN_PATH environment variable (':'-separated);
//   3. <directory of the running binary>/../lib/mthrl/plugins (the build and install layout).
// Every file named mthrl_*.so in those directories is loaded with RTLD_NOW | RTLD_LOCAL.
//
// Lifetime: an object made by a plugin is returned as a shared_ptr whose deleter holds a
// reference to the plugin's library, so the code of the object can never be unmapped under it.
// By default libraries are also pinned for the whole process (Lifetime::kPinned); kRefCounted
// lets the last reference unload a library, which tests use to prove that objects hold theirs.

#include <concepts>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/plugin.hpp"

namespace mthrl {

// A plugin that cannot be used. what() is one line: "<file>: <reason>".
class MTHRL_API PluginError : public std::runtime_error {
 public:
  PluginError(std::filesystem::path file, std::string reason);
  const std::filesystem::path& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path file_;
  std::string reason_;
};

class LoadedPlugin;  // a library and its descriptor (registry.cpp)

class Env;
class Policy;
class Guidance;
class Safety;

// The interfaces a plugin can make: Env, Policy, Guidance or Safety (registry_inl.hpp maps each
// to its PluginKind).
template <class T>
concept PluginInterface = std::same_as<T, Env> || std::same_as<T, Policy> ||
    std::same_as<T, Guidance> || std::same_as<T, Safety>;

// What the registry knows of one plugin.
struct PluginInfo {
  std::filesystem::path file;
  const PluginDescriptor* descriptor = nullptr;
};

class MTHRL_API Registry {
 public:
  enum class Lifetime { kPinned, kRefCounted };
  struct Options {
    std::vector<std::filesystem::path> plugin_dirs{};  // searched first, in order
    bool use_environment = true;                       // read MTHRL_PLUGIN_PATH
    bool use_default_dir = true;                       // <exe>/../lib/mthrl/plugins
    Lifetime lifetime = Lifetime::kPinned;
  };

  Registry();
  explicit Registry(Options options);
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // The directories that discover() searches, in order (non-existent ones included).
  std::vector<std::filesystem::path> search_path() const;

  // Loads every plugin on the search path. Throws PluginError for the first unusable one (no
  // descriptor, handshake mismatch, duplicate name, failed load); nothing is registered then.
  void discover();

  // Loads one library file explicitly (also used by discover()).
  void load(const std::filesystem::path& file);

  // Every registered plugin, sorted by kind then name.
  std::vector<PluginInfo> plugins() const;

  // The plugin `name` of `kind`; throws std::runtime_error listing the available plugins of that
  // kind (with a did-you-mean) when there is none.
  const PluginInfo& find(PluginKind kind, const std::string& name) const;

  // The plugin (of any kind) that contributes host command `command`, or nullptr.
  const PluginInfo* find_command(const std::string& command) const;

  // Makes an object of plugin `name` of T's kind. The factory's exceptions propagate
  // (ConfigError for bad settings); any other failure is reported as PluginError naming the file.
  template <PluginInterface T>
  std::shared_ptr<T> create(const std::string& name, const Settings& settings) const;

 private:
  std::shared_ptr<PluginObject> create_object(PluginKind kind, const std::string& name,
                                              const Settings& settings) const;
  Options options_;
  std::map<std::string, std::shared_ptr<LoadedPlugin>> by_key_;  // "<kind>/<name>"
};

// The PluginKind that makes T.
template <PluginInterface T>
constexpr PluginKind kind_of();

}  // namespace mthrl

#include "mthrl/registry_inl.hpp"
