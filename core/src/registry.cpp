#include "mthrl/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <cstring>
#include <set>

#include "handshake_check.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/suggest.hpp"

namespace mthrl {

namespace fs = std::filesystem;
using Library = boost::dll::shared_library;

class LoadedPlugin {
 public:
  PluginInfo info;
  std::shared_ptr<Library> library;
};

namespace {

// Libraries loaded under Lifetime::kPinned stay referenced until the process exits. Deliberately
// leaked: destroying it at exit could unmap code that static destructors still run.
std::vector<std::shared_ptr<Library>>& pinned_libraries() {
  static auto* pinned = new std::vector<std::shared_ptr<Library>>();
  return *pinned;
}

std::string key_of(PluginKind kind, const std::string& name) {
  return fmt::format("{}/{}", to_string(kind), name);
}

bool is_plugin_file(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.starts_with("mthrl_") && path.extension() == ".so";
}

// The checks a descriptor must pass before anything uses it.
void check_descriptor(const fs::path& file, const PluginDescriptor& d) {
  if (d.name.empty()) throw PluginError(file, "descriptor has an empty name");
  if (static_cast<std::uint32_t>(d.kind) > static_cast<std::uint32_t>(PluginKind::kSafety)) {
    throw PluginError(file, fmt::format("descriptor has an unknown kind ({})",
                                        static_cast<std::uint32_t>(d.kind)));
  }
  if (!d.create) throw PluginError(file, fmt::format("plugin '{}' has no factory", d.name));
  std::set<std::string> seen;
  for (const auto& key : d.keys) {
    if (!seen.insert(key.name()).second) {
      throw PluginError(file,
                        fmt::format("plugin '{}' declares key '{}' twice", d.name, key.name()));
    }
    std::string problem = key.check(key.default_value());
    if (!problem.empty()) {
      throw PluginError(
          file, fmt::format("plugin '{}': default of key '{}' {}", d.name, key.name(), problem));
    }
  }
}

// Boost.DLL wraps dlerror() as "... (dlerror system message: <path>: <reason>): <errno text>";
// the reason alone is what the user needs (the path is already at the start of the line).
std::string loader_message(const std::string& text, const fs::path& file) {
  const std::string marker = "dlerror system message: ";
  std::size_t start = text.find(marker);
  std::size_t end = text.rfind("): ");
  if (start == std::string::npos || end == std::string::npos || end < start) return text;
  std::string reason = text.substr(start + marker.size(), end - start - marker.size());
  const std::string prefix = file.string() + ": ";
  if (reason.starts_with(prefix)) reason.erase(0, prefix.size());
  return reason;
}

}  // namespace

PluginError::PluginError(fs::path file, std::string reason)
    : std::runtime_error(fmt::format("{}: {}", file.string(), reason)),
      file_(std::move(file)),
      reason_(std::move(reason)) {}

Registry::Registry() : Registry(Options{}) {}
Registry::Registry(Options options) : options_(std::move(options)) {}
Registry::~Registry() = default;

std::vector<fs::path> Registry::search_path() const {
  std::vector<fs::path> dirs = options_.plugin_dirs;
  if (options_.use_environment) {
    if (const char* env = std::getenv("MTHRL_PLUGIN_PATH")) {
      std::string list = env;
      for (std::size_t start = 0; start <= list.size();) {
        std::size_t end = std::min(list.find(':', start), list.size());
        if (end > start) dirs.emplace_back(list.substr(start, end - start));
        start = end + 1;
      }
    }
  }
  if (options_.use_default_dir) {
    dirs.push_back(boost::dll::program_location().parent_path().parent_path() / "lib" / "mthrl" /
                   "plugins");
  }
  return dirs;
}

void Registry::discover() {
  // Load into a scratch registry so that a failure registers nothing.
  Registry scratch(options_);
  std::set<fs::path> seen;
  for (const auto& dir : search_path()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.is_regular_file() && is_plugin_file(entry.path())) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      // The same file reached through two directories of the path is one plugin, not two.
      if (seen.insert(fs::weakly_canonical(file)).second) scratch.load(file);
    }
  }
  for (auto& [key, plugin] : scratch.by_key_) by_key_.insert_or_assign(key, plugin);
}

void Registry::load(const fs::path& file) {
  auto plugin = std::make_shared<LoadedPlugin>();
  plugin->info.file = file;
  try {
    plugin->library = std::make_shared<Library>(
        file, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError(file, "cannot load library: " + loader_message(e.what(), file));
  }
  if (!plugin->library->has("mthrl_plugin")) {
    throw PluginError(file,
                      "no plugin descriptor: the library exports no 'mthrl_plugin' "
                      "(is MTHRL_PLUGIN(...) missing?)");
  }
  const PluginEntry* entry = plugin->library->get_alias<const PluginEntry*()>("mthrl_plugin")();
  if (entry == nullptr) throw PluginError(file, "'mthrl_plugin' returned no entry");
  std::string mismatch = handshake_mismatch(entry->handshake, host_handshake());
  if (!mismatch.empty()) throw PluginError(file, "incompatible build: " + mismatch);
  try {
    plugin->info.descriptor = &entry->describe();
  } catch (const std::exception& e) {
    throw PluginError(file, fmt::format("describing the plugin failed: {}", e.what()));
  }
  check_descriptor(file, *plugin->info.descriptor);

  const PluginDescriptor& d = *plugin->info.descriptor;
  const std::string key = key_of(d.kind, d.name);
  if (auto it = by_key_.find(key); it != by_key_.end()) {
    throw PluginError(file, fmt::format("duplicate {} plugin '{}': also provided by {}",
                                        to_string(d.kind), d.name, it->second->info.file.string()));
  }
  for (const auto& command : d.commands) {
    if (const PluginInfo* other = find_command(command.name)) {
      throw PluginError(file, fmt::format("duplicate command '{}': also provided by {}",
                                          command.name, other->file.string()));
    }
  }
  if (options_.lifetime == Lifetime::kPinned) pinned_libraries().push_back(plugin->library);
  by_key_.emplace(key, std::move(plugin));
}

std::vector<PluginInfo> Registry::plugins() const {
  std::vector<PluginInfo> list;
  for (const auto& [key, plugin] : by_key_) list.push_back(plugin->info);
  std::sort(list.begin(), list.end(), [](const PluginInfo& a, const PluginInfo& b) {
    if (a.descriptor->kind != b.descriptor->kind) return a.descriptor->kind < b.descriptor->kind;
    return a.descriptor->name < b.descriptor->name;
  });
  return list;
}

const PluginInfo& Registry::find(PluginKind kind, const std::string& name) const {
  auto it = by_key_.find(key_of(kind, name));
  if (it == by_key_.end()) {
    std::vector<std::string> names;
    for (const auto& [key, plugin] : by_key_) {
      if (plugin->info.descriptor->kind == kind) names.push_back(plugin->info.descriptor->name);
    }
    std::string hint = closest_match(name, names);
    throw std::runtime_error(
        fmt::format("no {} plugin named '{}'{}", to_string(kind), name,
                    !hint.empty()   ? fmt::format("; did you mean '{}'?", hint)
                    : names.empty() ? fmt::format(" (no {} plugin is installed)", to_string(kind))
                                    : fmt::format(" (available: {})", fmt::join(names, ", "))));
  }
  return it->second->info;
}

const PluginInfo* Registry::find_command(const std::string& command) const {
  for (const auto& [key, plugin] : by_key_) {
    for (const auto& c : plugin->info.descriptor->commands) {
      if (c.name == command) return &plugin->info;
    }
  }
  return nullptr;
}

std::shared_ptr<PluginObject> Registry::create_object(PluginKind kind, const std::string& name,
                                                      const Settings& settings) const {
  const PluginInfo& info = find(kind, name);
  std::shared_ptr<Library> library = by_key_.at(key_of(kind, name))->library;
  std::unique_ptr<PluginObject> object;
  try {
    object = info.descriptor->create(settings);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginError(info.file, fmt::format("{} plugin '{}' failed to create: {}", to_string(kind),
                                             name, e.what()));
  } catch (...) {
    throw PluginError(info.file, fmt::format("{} plugin '{}' failed to create: unknown exception",
                                             to_string(kind), name));
  }
  if (!object) {
    throw PluginError(info.file,
                      fmt::format("{} plugin '{}' returned no object", to_string(kind), name));
  }
  // The deleter owns a reference to the library: the object's code stays mapped while it lives.
  return std::shared_ptr<PluginObject>(object.release(), [library](PluginObject* p) { delete p; });
}

}  // namespace mthrl
