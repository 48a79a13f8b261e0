#pragma once
// What every verb of the host shares: the plugin search options from the command line and the
// registry discovered with them.

#include <filesystem>
#include <string>
#include <vector>

#include "mthrl/registry.hpp"

namespace mthrl::host {

// Exit statuses of the host.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the job itself failed
inline constexpr int kExitBadInput = 2;  // bad usage, config or plugin: nothing was run

struct HostContext {
  std::vector<std::filesystem::path> plugin_dirs;  // from --plugin-dir, in order
  Registry registry;

  // Collects every `--plugin-dir DIR` / `--plugin-dir=DIR` from argv (they may appear before or
  // after the verb), so that plugins can be discovered before the rest of the command line is
  // parsed: plugin-contributed verbs are only known after discovery.
  static std::vector<std::filesystem::path> scan_plugin_dirs(int argc, char** argv);

  explicit HostContext(std::vector<std::filesystem::path> dirs);
};

}  // namespace mthrl::host
