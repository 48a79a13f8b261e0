#include "mthrl/config/schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "mthrl/config/error.hpp"
#include "mthrl/config/scalar.hpp"
#include "mthrl/config/suggest.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/runner_options.hpp"
#include "mthrl/runner/shaping.hpp"

namespace mthrl {
namespace {

// --- Values: scalars read by mthrl/config/scalar.hpp, lists of them ---

template <class T, class Parse>
std::vector<T> parse_list(const ConfigNode& node, const std::string& path, Parse parse) {
  if (!node.is_sequence()) throw_type_error(node, path, "a list");
  std::vector<T> values;
  for (const auto& item : node.items()) values.push_back(parse(item, path));
  return values;
}

Value parse_value(const KeySpec& spec, const ConfigNode& node, const std::string& path) {
  switch (spec.type()) {
    case KeyType::kBool:
      return parse_bool(node, path);
    case KeyType::kInt:
      return parse_int(node, path);
    case KeyType::kReal:
      return parse_real(node, path);
    case KeyType::kString:
    case KeyType::kChoice:
      return parse_string(node, path);
    case KeyType::kRealList:
      return parse_list<double>(node, path, parse_real);
    case KeyType::kIntList:
      return parse_list<std::int64_t>(node, path, parse_int);
  }
  throw_type_error(node, path, "a value");
}

// --- Walking a section: nested maps become dotted key names ---

struct Walk {
  const std::vector<KeySpec>& keys;
  std::string owner;               // "env plugin 'highway'", "the runner"
  bool skips_plugin = true;        // a plugin section's `plugin:` names it, it is no key
  std::vector<std::string> names;  // every declared key
  Settings& settings;

  const KeySpec* spec_of(const std::string& name) const {
    for (const auto& key : keys) {
      if (key.name() == name) return &key;
    }
    return nullptr;
  }
  bool is_prefix(const std::string& prefix) const {
    for (const auto& name : names) {
      if (name.starts_with(prefix + ".")) return true;
    }
    return false;
  }

  void visit(const ConfigNode& map, const std::string& prefix) {
    for (const auto& [key, value] : map.entries()) {
      if (prefix.empty() && key == "plugin" && skips_plugin) continue;
      const std::string name = prefix.empty() ? key : prefix + "." + key;
      const std::string path = settings.path(name);
      if (const KeySpec* spec = spec_of(name)) {
        Value parsed = parse_value(*spec, value, path);
        std::string problem = spec->check(parsed);
        if (!problem.empty()) throw ConfigError(value.where(), path, problem);
        settings.put(name, std::move(parsed), value.where(), true);
      } else if (is_prefix(name)) {
        if (!value.is_map()) throw_type_error(value, path, "a map");
        visit(value, name);
      } else {
        throw ConfigError(
            map.key_where(key), path,
            fmt::format("unknown key for {}{}", owner, suggestion(key, level_names(prefix))));
      }
    }
  }

  // The declared names one level below `prefix` ("reward" for "reward.collision" at top level).
  std::vector<std::string> level_names(const std::string& prefix) const {
    std::set<std::string> level;
    for (const auto& name : names) {
      if (!prefix.empty() && !name.starts_with(prefix + ".")) continue;
      std::string rest = prefix.empty() ? name : name.substr(prefix.size() + 1);
      level.insert(rest.substr(0, rest.find('.')));
    }
    return {level.begin(), level.end()};
  }
};

std::vector<std::string> plugin_names(const Registry& registry, PluginKind kind) {
  std::vector<std::string> names;
  for (const auto& info : registry.plugins()) {
    if (info.descriptor->kind == kind) names.push_back(info.descriptor->name);
  }
  return names;
}

}  // namespace

const SectionConfig* ExperimentConfig::find(const std::string& section) const {
  for (const auto& s : sections) {
    if (s.section == section) return &s;
  }
  return nullptr;
}

const std::vector<SectionRule>& section_rules() {
  static const std::vector<SectionRule> rules = {{"env", PluginKind::kEnv},
                                                 {"guidance", PluginKind::kGuidance},
                                                 {"high", PluginKind::kPolicy},
                                                 {"low", PluginKind::kPolicy},
                                                 {"safety", PluginKind::kSafety}};
  return rules;
}

namespace {

Settings validate_keys(const ConfigNode& node, const std::string& section,
                       const std::vector<KeySpec>& keys, std::string owner, bool skips_plugin) {
  Settings settings(section);
  if (!node.is_map() && node.kind() != ConfigNode::Kind::kNull) {
    throw_type_error(node, section, "a map of settings");
  }
  Walk walk{keys, std::move(owner), skips_plugin, {}, settings};
  for (const auto& key : keys) walk.names.push_back(key.name());
  if (node.is_map()) walk.visit(node, "");
  for (const auto& key : keys) {
    if (!settings.is_set(key.name())) {
      settings.put(key.name(), key.default_value(), node.where(), false);
    }
  }
  return settings;
}

}  // namespace

Settings validate_section(const ConfigNode& node, const std::string& section,
                          const PluginDescriptor& descriptor) {
  return validate_keys(node, section, descriptor.keys,
                       fmt::format("{} plugin '{}'", to_string(descriptor.kind), descriptor.name),
                       true);
}

Settings validate_runner_section(const ConfigNode* node) {
  static const std::vector<KeySpec> keys = runner::runner_keys();
  const ConfigNode empty = ConfigNode::map(SourceLocation{"<defaults>", 0, 0});
  return validate_keys(node != nullptr ? *node : empty, "runner", keys, "the runner", false);
}

ExperimentConfig validate_experiment(const ConfigNode& root, const Registry& registry) {
  std::vector<std::string> section_names;
  for (const auto& rule : section_rules()) section_names.push_back(rule.name);
  section_names.push_back("runner");
  section_names.push_back("shaping");
  for (const auto& [key, value] : root.entries()) {
    bool known = std::find(section_names.begin(), section_names.end(), key) != section_names.end();
    if (!known) {
      throw ConfigError(root.key_where(key), key,
                        "unknown section" + suggestion(key, section_names));
    }
  }

  ExperimentConfig config;
  config.runner = validate_runner_section(root.find("runner"));
  if (const ConfigNode* shaping = root.find("shaping")) {
    static const std::vector<KeySpec> keys = runner::shaping_keys();
    config.shaping = validate_keys(*shaping, "shaping", keys, "the shaping section", false);
  }
  for (const auto& rule : section_rules()) {
    const ConfigNode* section = root.find(rule.name);
    if (section == nullptr) continue;
    std::vector<std::string> available = plugin_names(registry, rule.kind);
    const std::string list = available.empty()
                                 ? "none is installed"
                                 : fmt::format("available: {}", fmt::join(available, ", "));
    if (!section->is_map()) throw_type_error(*section, rule.name, "a map with 'plugin: NAME'");
    const ConfigNode* plugin = section->find("plugin");
    if (plugin == nullptr) {
      throw ConfigError(
          root.key_where(rule.name), std::string(rule.name) + ".plugin",
          fmt::format("missing: name the {} plugin ({})", to_string(rule.kind), list));
    }
    const std::string name = parse_string(*plugin, std::string(rule.name) + ".plugin");
    if (std::find(available.begin(), available.end(), name) == available.end()) {
      std::string hint = closest_match(name, available);
      throw ConfigError(plugin->where(), std::string(rule.name) + ".plugin",
                        fmt::format("no {} plugin named '{}'{}{}", to_string(rule.kind), name,
                                    hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint),
                                    hint.empty() ? " (" + list + ")" : ""));
    }
    const PluginInfo& info = registry.find(rule.kind, name);
    config.sections.push_back(SectionConfig{
        rule.name, rule.kind, name, validate_section(*section, rule.name, *info.descriptor)});
  }
  return config;
}

Settings make_settings(const PluginDescriptor& descriptor, const std::string& yaml_text,
                       const std::string& section, const std::string& origin) {
  return validate_section(parse_yaml(yaml_text, origin), section, descriptor);
}

}  // namespace mthrl
