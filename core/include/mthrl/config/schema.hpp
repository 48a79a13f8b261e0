#pragma once
// The strict schema of an experiment config, built from the plugins' declared keys.
//
// A config file has these top-level sections, each optional:
//   env: {plugin: NAME, ...}        an Env plugin and its keys
//   guidance: {plugin: NAME, ...}   a Guidance plugin
//   high: {plugin: NAME, ...}       the high-level Policy plugin
//   low: {plugin: NAME, ...}        the low-level Policy plugin
//   safety: {plugin: NAME, ...}     a Safety plugin
//   runner: {...}                   the training loop's own keys (runner/runner_options.hpp)
// Validation reports the first problem as ConfigError with file:line:column, the key path and,
// for unknown names, a did-you-mean.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mthrl/config/settings.hpp"
#include "mthrl/config/yaml_tree.hpp"
#include "mthrl/export.hpp"
#include "mthrl/plugin.hpp"

namespace mthrl {

class Registry;

// One validated plugin section.
struct SectionConfig {
  std::string section;  // "env", "high", ...
  PluginKind kind = PluginKind::kEnv;
  std::string plugin;  // the plugin's name
  Settings settings;
};

// A validated experiment: one entry per plugin section present, in the order env, guidance,
// high, low, safety; the runner section, every key filled in (runner_options.hpp); and the
// shaping section where the config has one (runner/shaping.hpp), its keys filled in.
struct MTHRL_API ExperimentConfig {
  std::vector<SectionConfig> sections;
  Settings runner{"runner"};
  std::optional<Settings> shaping;
  const SectionConfig* find(const std::string& section) const;
};

// The plugin kind a top-level section takes.
struct SectionRule {
  const char* name;
  PluginKind kind;
};
MTHRL_API const std::vector<SectionRule>& section_rules();

// Checks the keys of one plugin section (a map node, `plugin:` excluded) against the declared
// keys and returns them with defaults filled in.
MTHRL_API Settings validate_section(const ConfigNode& node, const std::string& section,
                                    const PluginDescriptor& descriptor);

// Checks the `runner:` section (null when absent: every default) against runner::runner_keys().
MTHRL_API Settings validate_runner_section(const ConfigNode* node);

// Validates a whole composed config against the registered plugins.
MTHRL_API ExperimentConfig validate_experiment(const ConfigNode& root, const Registry& registry);

// Convenience for tests and tools: validates the YAML text of one plugin section (the keys only,
// without `plugin:`) against `descriptor`. `origin` names the text in error messages.
MTHRL_API Settings make_settings(const PluginDescriptor& descriptor, const std::string& yaml_text,
                                 const std::string& section = "test",
                                 const std::string& origin = "<inline>");

}  // namespace mthrl
