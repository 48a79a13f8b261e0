#pragma once
// How a YAML scalar becomes a value: the one rule for booleans, integers, numbers and strings that
// configs, `--set` overrides and sweep files share, so that a setting reads the same wherever it
// is written. Each reader throws ConfigError at the node (file:line:column) with the key path
// `path` and what it found instead.

#include <cstdint>
#include <string>

#include "mthrl/config/yaml_tree.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

// How an error names what a node holds: 'TEXT' for a scalar, else "nothing", "a list" or "a map".
MTHRL_API std::string describe_node(const ConfigNode& node);

// Throws ConfigError at `node`: "PATH: expected EXPECTED, got <describe_node(node)>".
[[noreturn]] MTHRL_API void throw_type_error(const ConfigNode& node, const std::string& path,
                                             const char* expected);

// `true` or `false` in any letter case, unquoted: a quoted "true" is a string.
MTHRL_API bool parse_bool(const ConfigNode& node, const std::string& path);

// A decimal integer with an optional sign, unquoted; one outside the int64 range is refused as
// out of range rather than wrapped.
MTHRL_API std::int64_t parse_int(const ConfigNode& node, const std::string& path);

// A decimal number, or YAML's `.inf` / `-.inf`, unquoted; NaN and overflow are refused.
MTHRL_API double parse_real(const ConfigNode& node, const std::string& path);

// Any scalar's text, quoted or not.
MTHRL_API std::string parse_string(const ConfigNode& node, const std::string& path);

}  // namespace mthrl
