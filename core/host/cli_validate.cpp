// `mthrl validate FILE [--set KEY=VALUE]... [--resolved OUT]`: composes and checks a config,
// constructs every plugin object it names (so plugins' own semantic checks run too), and runs
// nothing.

#include <fmt/format.h>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/resolved.hpp"
#include "mthrl/config/schema.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

struct ValidateArgs {
  std::string file;
  std::vector<std::string> overrides;
  std::string resolved_out;
  bool print = false;
};

// Builds the object of one section and drops it: construction is where plugins reject settings
// the schema cannot express.
void construct(const Registry& registry, const SectionConfig& section) {
  switch (section.kind) {
    case PluginKind::kEnv:
      registry.create<Env>(section.plugin, section.settings);
      break;
    case PluginKind::kPolicy:
      registry.create<Policy>(section.plugin, section.settings);
      break;
    case PluginKind::kGuidance:
      registry.create<Guidance>(section.plugin, section.settings);
      break;
    case PluginKind::kSafety:
      registry.create<Safety>(section.plugin, section.settings);
      break;
  }
}

int validate_verb(const Registry& registry, const ValidateArgs& args) {
  ConfigNode root = compose_config(args.file, args.overrides);
  ExperimentConfig config = validate_experiment(root, registry);
  for (const auto& section : config.sections) construct(registry, section);
  if (!args.resolved_out.empty()) write_resolved_config(args.resolved_out, config, registry);
  if (args.print) {
    fmt::print("{}", resolved_config(config, registry).to_yaml());
    return kExitOk;
  }
  std::vector<std::string> parts;
  for (const auto& s : config.sections) parts.push_back(fmt::format("{}: {}", s.section, s.plugin));
  fmt::print("{}: OK ({})\n", args.file,
             parts.empty() ? "no sections" : fmt::format("{}", fmt::join(parts, ", ")));
  return kExitOk;
}

}  // namespace

Handler add_validate_verb(CLI::App& app, HostContext& context) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* verb = app.add_subcommand("validate", "Check a config without running it");
  verb->add_option("FILE", args->file, "The experiment config (YAML)")->required();
  verb->add_option("--set", args->overrides, "Override a key, e.g. --set env.lanes=4 (repeatable)")
      ->type_name("KEY=VALUE");
  verb->add_option("--resolved", args->resolved_out,
                   "Write the resolved config (every key, defaults included) to this file")
      ->type_name("OUT");
  verb->add_flag("--print", args->print, "Print the resolved config instead of OK");
  return [&context, args] { return validate_verb(context.registry, *args); };
}

}  // namespace mthrl::host
