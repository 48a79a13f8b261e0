#include "mthrl/plugin.hpp"

namespace mthrl {

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::kEnv:
      return "env";
    case PluginKind::kPolicy:
      return "policy";
    case PluginKind::kGuidance:
      return "guidance";
    case PluginKind::kSafety:
      return "safety";
  }
  return "unknown";
}

const Handshake& host_handshake() {
  static const Handshake handshake = MTHRL_HANDSHAKE;
  return handshake;
}

}  // namespace mthrl
