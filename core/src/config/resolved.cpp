#include "mthrl/config/resolved.hpp"

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/runner_options.hpp"
#include "mthrl/runner/shaping.hpp"

namespace mthrl {
namespace {

const SourceLocation kResolved{"<resolved>", 0, 0};

template <class T>
ConfigNode list_node(const std::vector<T>& values) {
  ConfigNode list = ConfigNode::sequence(kResolved);
  for (const T& v : values) list.push_back(ConfigNode::scalar(format_value(Value(v)), kResolved));
  return list;
}

ConfigNode value_node(const KeySpec& spec, const Value& value) {
  if (const auto* l = std::get_if<std::vector<double>>(&value)) return list_node(*l);
  if (const auto* l = std::get_if<std::vector<std::int64_t>>(&value)) return list_node(*l);
  // Free strings are quoted so that "3" or "true" read back as strings.
  return ConfigNode::scalar(format_value(value), kResolved, spec.type() == KeyType::kString);
}

// Puts `value` at the dotted `name` below `section`, creating intermediate maps.
void put(ConfigNode& section, const std::string& name, ConfigNode value) {
  ConfigNode* node = &section;
  std::size_t start = 0;
  for (std::size_t dot = name.find('.'); dot != std::string::npos; dot = name.find('.', start)) {
    const std::string part = name.substr(start, dot - start);
    if (node->find(part) == nullptr) node->set(part, ConfigNode::map(kResolved), kResolved);
    node = node->find(part);
    start = dot + 1;
  }
  node->set(name.substr(start), std::move(value), kResolved);
}

// The keys of one section in declaration order, but for those omitted at their default.
void put_keys(ConfigNode& node, const std::vector<KeySpec>& keys, const Settings& settings) {
  for (const auto& key : keys) {
    const Value& value = settings.values().at(key.name());
    if (key.is_omitted_at_default() && value == key.default_value()) continue;
    put(node, key.name(), value_node(key, value));
  }
}

}  // namespace

ConfigNode resolved_config(const ExperimentConfig& config, const Registry& registry) {
  ConfigNode root = ConfigNode::map(kResolved);
  for (const auto& section : config.sections) {
    const PluginDescriptor& d = *registry.find(section.kind, section.plugin).descriptor;
    ConfigNode node = ConfigNode::map(kResolved);
    node.set("plugin", ConfigNode::scalar(section.plugin, kResolved), kResolved);
    put_keys(node, d.keys, section.settings);
    root.set(section.section, std::move(node), kResolved);
  }
  ConfigNode runner = ConfigNode::map(kResolved);
  put_keys(runner, runner::runner_keys(), config.runner);
  root.set("runner", std::move(runner), kResolved);
  // Only where the config has one: a config without shaping resolves as before it existed.
  if (config.shaping) {
    ConfigNode shaping = ConfigNode::map(kResolved);
    put_keys(shaping, runner::shaping_keys(), *config.shaping);
    root.set("shaping", std::move(shaping), kResolved);
  }
  return root;
}

void write_resolved_config(const std::filesystem::path& path, const ExperimentConfig& config,
                           const Registry& registry) {
  write_file_atomically(path, resolved_config(config, registry).to_yaml());
}

}  // namespace mthrl
