// `mthrl plugins [NAME]` and the pass-through verbs that plugins contribute.

#include <fmt/format.h>

#include <algorithm>

#include "mthrl/config/suggest.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

void list_plugins(const Registry& registry) {
  std::vector<PluginInfo> plugins = registry.plugins();
  if (plugins.empty()) {
    fmt::print("no plugins found; searched:\n");
    for (const auto& dir : registry.search_path()) fmt::print("  {}\n", dir.string());
    return;
  }
  std::size_t name_width = 4;
  for (const auto& p : plugins) name_width = std::max(name_width, p.descriptor->name.size());
  fmt::print("{:<9} {:<{}} {:<8} {}\n", "KIND", "NAME", name_width, "VERSION", "SUMMARY");
  for (const auto& p : plugins) {
    const PluginDescriptor& d = *p.descriptor;
    fmt::print("{:<9} {:<{}} {:<8} {}\n", to_string(d.kind), d.name, name_width, d.version,
               d.summary);
  }
}

void show_plugin(const PluginInfo& info) {
  const PluginDescriptor& d = *info.descriptor;
  fmt::print("{} plugin '{}' {}\n  {}\n  file: {}\n", to_string(d.kind), d.name, d.version,
             d.summary, info.file.string());
  for (const auto& command : d.commands) {
    fmt::print("  command: mthrl {}  ({})\n", command.name, command.summary);
  }
  if (d.keys.empty()) {
    fmt::print("\n  no config keys\n");
    return;
  }
  fmt::print("\n  config keys ({}: plugin: {}):\n", to_string(d.kind), d.name);
  for (const auto& key : d.keys) {
    std::string range = key.describe_range();
    fmt::print("    {}  ({}, default {}{})\n", key.name(), to_string(key.type()),
               format_value(key.default_value()), range.empty() ? "" : ", " + range);
    if (!key.documentation().empty()) fmt::print("        {}\n", key.documentation());
  }
}

int plugins_verb(const Registry& registry, const std::string& name) {
  if (name.empty()) {
    list_plugins(registry);
    return kExitOk;
  }
  std::vector<std::string> names;
  bool found = false;
  for (const auto& info : registry.plugins()) {
    names.push_back(info.descriptor->name);
    if (info.descriptor->name != name) continue;
    if (found) fmt::print("\n");
    show_plugin(info);
    found = true;
  }
  if (!found) {
    throw std::invalid_argument(
        fmt::format("no plugin named '{}'{}", name, suggestion(name, names)));
  }
  return kExitOk;
}

}  // namespace

Handler add_plugins_verb(CLI::App& app, HostContext& context) {
  CLI::App* verb = app.add_subcommand("plugins", "List plugins, or show one plugin's config keys");
  auto name = std::make_shared<std::string>();
  verb->add_option("NAME", *name, "A plugin name: show its keys, types, defaults, ranges, docs");
  return [&context, name] { return plugins_verb(context.registry, *name); };
}

std::vector<std::pair<CLI::App*, Handler>> add_plugin_verbs(CLI::App& app, HostContext& context) {
  std::vector<std::pair<CLI::App*, Handler>> verbs;
  for (const auto& info : context.registry.plugins()) {
    for (const auto& command : info.descriptor->commands) {
      CLI::App* verb = app.add_subcommand(
          command.name, fmt::format("{} (from {} plugin '{}')", command.summary,
                                    to_string(info.descriptor->kind), info.descriptor->name));
      // Everything after the verb belongs to the plugin, including --help.
      verb->prefix_command();
      verb->set_help_flag();
      const PluginCommand* cmd = &command;
      verbs.emplace_back(verb, [verb, cmd] {
        try {
          return cmd->run(verb->remaining());
        } catch (const std::exception& e) {
          throw std::invalid_argument(fmt::format("{}: {}", cmd->name, e.what()));
        }
      });
    }
  }
  return verbs;
}

}  // namespace mthrl::host
