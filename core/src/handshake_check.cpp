#include "handshake_check.hpp"

#include <fmt/format.h>

#include <cstring>

namespace mthrl {
namespace {

template <class T>
std::string differs(const char* what, T plugin, T host) {
  if (plugin == host) return "";
  return fmt::format("{} is {} in the plugin, {} in the host", what, plugin, host);
}

}  // namespace

std::string handshake_mismatch(const Handshake& plugin, const Handshake& host) {
  // The magic and ABI version come first: if they differ nothing after them can be trusted.
  if (plugin.magic != host.magic) return "not an mthrl plugin handshake (bad magic number)";
  if (plugin.abi_version != host.abi_version) {
    return fmt::format(
        "plugin ABI version {} (host expects {}); rebuild the plugin against "
        "this SDK",
        plugin.abi_version, host.abi_version);
  }
  // Layouts first: a size or alignment that differs is the concrete danger; the ABI markers
  // below catch what layouts cannot show (e.g. a changed name mangling).
  for (int i = 0; i < kLayoutCount; ++i) {
    const TypeLayout& p = plugin.layouts[i];
    const TypeLayout& h = host.layouts[i];
    const std::string type = h.name;
    if (p.size != h.size) return differs(("sizeof(" + type + ")").c_str(), p.size, h.size);
    if (p.align != h.align) return differs(("alignof(" + type + ")").c_str(), p.align, h.align);
  }
  for (std::string m :
       {differs("__GXX_ABI_VERSION", plugin.gxx_abi_version, host.gxx_abi_version),
        differs("_GLIBCXX_USE_CXX11_ABI", plugin.cxx11_string_abi, host.cxx11_string_abi),
        differs("EIGEN_MAX_ALIGN_BYTES", plugin.eigen_max_align_bytes,
                host.eigen_max_align_bytes)}) {
    if (!m.empty()) return m;
  }
  if (plugin.sdk_headers_hash != host.sdk_headers_hash) {
    return fmt::format(
        "built against other SDK headers (header hash {:016x} in the plugin, {:016x} in the "
        "host); rebuild the plugin against this SDK",
        plugin.sdk_headers_hash, host.sdk_headers_hash);
  }
  // The compiler string itself is informational: equal ABI markers and layouts are what count.
  return "";
}

}  // namespace mthrl
