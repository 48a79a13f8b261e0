#include "host_context.hpp"

#include <string_view>

namespace mthrl::host {

std::vector<std::filesystem::path> HostContext::scan_plugin_dirs(int argc, char** argv) {
  constexpr std::string_view kFlag = "--plugin-dir";
  std::vector<std::filesystem::path> dirs;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (arg == "--") break;
    if (arg == kFlag && i + 1 < argc) {
      dirs.emplace_back(argv[++i]);
    } else if (arg.starts_with(kFlag) && arg.size() > kFlag.size() && arg[kFlag.size()] == '=') {
      dirs.emplace_back(std::string(arg.substr(kFlag.size() + 1)));
    }
  }
  return dirs;
}

HostContext::HostContext(std::vector<std::filesystem::path> dirs)
    : plugin_dirs(dirs), registry(Registry::Options{.plugin_dirs = std::move(dirs)}) {}

}  // namespace mthrl::host
