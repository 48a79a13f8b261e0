#pragma once
// Python config dicts -> the highway env's validated HighwayConfig, through the same schema as a
// YAML `env:` section (mthrl::validate_section over the plugin's declared keys), so a dict gets
// the YAML checks and messages: "env.lanes: must be >= 1, got 0", "unknown key ... did you
// mean ...". A dict has no file position, so messages start at the key path.

#include <pybind11/pybind11.h>

#include <string>

#include "env_config.hpp"

namespace mthrl_python {

// `config` is None (every default) or a dict of the `env:` keys; nested dicts for dotted keys
// ({"reward": {"model": "highway_env"}}) and dotted names are not mixed. An optional
// `plugin: highway` entry is accepted. Throws mthrl::ConfigError.
highway::HighwayConfig highway_config_from_python(pybind11::handle config);

// The `env:` section of a YAML experiment file (its `include:`s composed), validated with file,
// line and column in the errors.
highway::HighwayConfig highway_config_from_yaml(const std::string& path);

}  // namespace mthrl_python
