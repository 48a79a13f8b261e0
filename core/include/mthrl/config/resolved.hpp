#pragma once
// The resolved config: every section with its plugin and EVERY declared key, defaults included,
// in declaration order. It is what a run actually used, written into each run directory so that a
// result can be reproduced without the original files and overrides.

#include <filesystem>

#include "mthrl/config/schema.hpp"
#include "mthrl/config/yaml_tree.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

MTHRL_API ConfigNode resolved_config(const ExperimentConfig& config, const Registry& registry);

// Writes resolved_config(...) as YAML to `path`, atomically.
MTHRL_API void write_resolved_config(const std::filesystem::path& path,
                                     const ExperimentConfig& config, const Registry& registry);

}  // namespace mthrl
