// mthrl: the host binary. It discovers plugins, then dispatches to a verb.
//
// Every failure ends in one line on stderr and a non-zero exit status: 2 for bad input (usage,
// config, plugin), 1 for a job that failed while running. Nothing escapes as a raw exception.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "host_context.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/suggest.hpp"
#include "verbs.hpp"

namespace {

using namespace mthrl::host;

// CLI11 would only say "a subcommand is required" for `mthrl tarin`; name the verb and suggest.
void reject_unknown_verb(const CLI::App& app, const std::string& verb) {
  if (verb.empty()) return;
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  if (std::find(names.begin(), names.end(), verb) == names.end()) {
    throw std::invalid_argument(
        fmt::format("unknown command '{}'{}", verb, mthrl::suggestion(verb, names)));
  }
}

int run(int argc, char** argv) {
  const PluginSearch search = PluginSearch::scan(argc, argv);
  for (const auto& dir : search.dirs) {
    if (!std::filesystem::is_directory(dir)) {
      throw std::invalid_argument(fmt::format("--plugin-dir {}: no such directory", dir.string()));
    }
  }
  HostContext context(search);

  CLI::App app{"mthrl: multi-timescale hierarchical RL for autonomous driving", "mthrl"};
  app.set_version_flag("--version", "mthrl " MTHRL_VERSION);
  app.require_subcommand(1);
  // Both are read by PluginSearch::scan before parsing; declared here for --help and validation.
  std::vector<std::string> scanned_dirs;
  app.add_option("--plugin-dir", scanned_dirs,
                 "Search this directory for plugins first (repeatable); then MTHRL_PLUGIN_PATH, "
                 "then <bin>/../lib/mthrl/plugins")
      ->type_name("DIR");
  bool scanned_only_given = false;
  app.add_flag("--no-default-plugins", scanned_only_given,
               "Search only the --plugin-dir directories (not MTHRL_PLUGIN_PATH, not the "
               "bundled plugins)");

  context.registry.discover();
  // The host's own verbs, each registered under its name (verbs.hpp).
  using AddVerb = Handler (*)(CLI::App&, HostContext&);
  const std::pair<const char*, AddVerb> own_verbs[] = {
      {"plugins", add_plugins_verb}, {"validate", add_validate_verb},
      {"train", add_train_verb},     {"eval", add_eval_verb},
      {"sweep", add_sweep_verb},     {"view", add_view_verb},
      {"plot", add_plot_verb},       {"tensorboard", add_tensorboard_verb}};
  std::vector<std::pair<CLI::App*, Handler>> verbs;
  for (const auto& [name, add] : own_verbs) {
    Handler handler = add(app, context);
    verbs.emplace_back(app.get_subcommand(name), std::move(handler));
  }
  for (auto& verb : add_plugin_verbs(app, context)) verbs.push_back(std::move(verb));

  reject_unknown_verb(app, search.verb);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int status = app.exit(e);
    return status == 0 ? kExitOk : kExitBadInput;
  }
  for (auto& [command, handler] : verbs) {
    if (command->parsed()) return handler();
  }
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const mthrl::ConfigError& e) {
    std::fprintf(stderr, "mthrl: config error: %s\n", e.what());
    return kExitBadInput;
  } catch (const mthrl::PluginError& e) {
    std::fprintf(stderr, "mthrl: plugin error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mthrl: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mthrl: error: %s\n", e.what());
    return kExitFailure;
  } catch (...) {
    std::fprintf(stderr, "mthrl: error: unknown exception\n");
    return kExitFailure;
  }
}
