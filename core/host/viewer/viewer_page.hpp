#pragma once
// The replay page of `mthrl view` (replay.html beside this header, compiled in at configure
// time), and the placeholder that the trace replaces.

#include <string_view>

namespace mthrl::host {

std::string_view viewer_page();
inline constexpr std::string_view kTracePlaceholder = "/*mthrl-trace*/";

}  // namespace mthrl::host
