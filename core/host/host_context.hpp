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
inline constexpr int kExitFailure = 1;   // the job itself failed
inline constexpr int kExitBadInput = 2;  // bad usage, config or plugin: nothing was run

// Where to look for plugins, as given on the command line.
struct PluginSearch {
  std::vector<std::filesystem::path> dirs;  // from --plugin-dir, in order
  bool only_given_dirs = false;             // --no-default-plugins
  std::string verb;                         // the first argument after them; empty if none

  // Collects every `--plugin-dir DIR` / `--plugin-dir=DIR` and `--no-default-plugins` from argv
  // (before the verb), so that plugins can be discovered before the rest of the command line is
  // parsed: plugin-contributed verbs are only known after discovery.
  static PluginSearch scan(int argc, char** argv);
};

struct HostContext {
  explicit HostContext(const PluginSearch& search);
  PluginSearch search;  // for the child processes of `mthrl sweep`, which must find the same
  Registry registry;
};

}  // namespace mthrl::host
