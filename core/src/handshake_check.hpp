#pragma once
// Comparing a plugin's handshake with the host's (internal to libmthrl_core).

#include <string>

#include "mthrl/plugin.hpp"

namespace mthrl {

// An empty string when `plugin` can be used by `host`; otherwise one clause naming the first
// field that differs and both values, e.g. "sizeof(std::string) is 8 in the plugin, 32 in the
// host".
std::string handshake_mismatch(const Handshake& plugin, const Handshake& host);

}  // namespace mthrl
