// libFuzzer target for the YAML config loader (mthrl/config/yaml_tree.hpp: parse_yaml, which
// load_config runs on every config and sweep file). An input is the text of a config
// (fuzz/corpus/config_loader/ holds small real ones, and alias bombs). The loader must return a
// tree within its limits or throw ConfigError; any other exception, crash, hang (aliases that
// expand) or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "mthrl/config/error.hpp"
#include "mthrl/config/yaml_tree.hpp"

namespace {

// Nodes and depth of a tree, to check the limits held.
std::size_t count(const mthrl::ConfigNode& node, int depth) {
  if (depth > mthrl::kMaxYamlDepth) __builtin_trap();
  std::size_t n = 1;
  if (node.is_sequence()) {
    for (const auto& item : node.items()) n += count(item, depth + 1);
  }
  if (node.is_map()) {
    for (const auto& [key, value] : node.entries()) n += count(value, depth + 1);
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mthrl::ConfigNode root = mthrl::parse_yaml(text, "fuzz.yaml");
    if (count(root, 0) > mthrl::kMaxYamlNodes + 1) __builtin_trap();
  } catch (const mthrl::ConfigError&) {
  }
  return 0;
}
