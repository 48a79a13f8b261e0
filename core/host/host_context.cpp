#include "host_context.hpp"

#include <string_view>

namespace mthrl::host {

PluginSearch PluginSearch::scan(int argc, char** argv) {
  constexpr std::string_view kFlag = "--plugin-dir";
  PluginSearch search;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    // Global options come before the verb; what follows belongs to the verb.
    if (!arg.starts_with("-")) {
      search.verb = arg;
      break;
    }
    if (arg == kFlag && i + 1 < argc) {
      search.dirs.emplace_back(argv[++i]);
    } else if (arg.starts_with(kFlag) && arg.size() > kFlag.size() && arg[kFlag.size()] == '=') {
      search.dirs.emplace_back(std::string(arg.substr(kFlag.size() + 1)));
    } else if (arg == "--no-default-plugins") {
      search.only_given_dirs = true;
    }
  }
  return search;
}

HostContext::HostContext(const PluginSearch& search)
    : search(search),
      registry(Registry::Options{.plugin_dirs = search.dirs,
                                 .use_environment = !search.only_given_dirs,
                                 .use_default_dir = !search.only_given_dirs}) {}

}  // namespace mthrl::host
