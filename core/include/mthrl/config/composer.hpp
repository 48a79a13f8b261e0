#pragma once
// Composing an experiment config from files and command-line overrides.
//
// A file may start with `include:` naming one file or a list of files (paths relative to the
// including file). The included files are loaded first, in order, each merged over the previous;
// the including file's own keys are merged last. So a method is a base file plus overrides:
//
//   # configs/mthrl_hs.yaml
//   include: mthrl_h.yaml
//   safety: {plugin: apf}
//
// Overrides from the command line, `--set env.lanes=4`, are applied after all files. The value is
// parsed as YAML, so `--set high.widths=[256,128]` sets a list.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mthrl/config/yaml_tree.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

// Loads `file` and everything it includes. Missing files, directories, files larger than
// kMaxConfigBytes, include cycles and YAML syntax errors are ConfigError at the position of the
// offending `include:` entry (or of the syntax error); so are trees beyond parse_yaml's limits.
inline constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;
MTHRL_API ConfigNode load_config(const std::filesystem::path& file);

// Applies one "key.path=value" override. `index` (1-based) names the argument in errors.
MTHRL_API void apply_override(ConfigNode& root, const std::string& assignment, int index);

// load_config(file) followed by every override, in order.
MTHRL_API ConfigNode compose_config(const std::filesystem::path& file,
                                    const std::vector<std::string>& overrides);

}  // namespace mthrl
