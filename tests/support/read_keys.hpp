#pragma once
// Reads a key table from YAML as the host would: the text is validated against the table's
// declarations (defaults filled in), then the table writes the options.

#include <string>

#include "mthrl/config/key_table.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/plugin.hpp"

namespace mthrl::testing {

// `section` and `origin` appear in the key paths and positions of errors.
template <class T>
T read_keys(const KeyTable<T>& table, const std::string& yaml, const std::string& section = "test",
            const std::string& origin = "<inline>") {
  PluginDescriptor descriptor;
  descriptor.kind = PluginKind::kPolicy;
  descriptor.name = "read_keys";
  descriptor.keys = table.specs();
  return table.read(make_settings(descriptor, yaml, section, origin));
}

}  // namespace mthrl::testing
