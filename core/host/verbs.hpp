#pragma once
// The host's verbs. Each registers a CLI11 subcommand and its handler; handlers run after
// parsing, report bad input by throwing, and return the exit status.

#include <CLI/CLI.hpp>
#include <functional>

#include "host_context.hpp"

namespace mthrl::host {

using Handler = std::function<int()>;

// `mthrl plugins [NAME]`: lists plugins, or shows one plugin's keys.
Handler add_plugins_verb(CLI::App& app, HostContext& context);

// `mthrl validate FILE [--set KEY=VALUE]... [--resolved OUT]`.
Handler add_validate_verb(CLI::App& app, HostContext& context);

// `mthrl train CONFIG [--set KEY=VALUE]... [--run-dir DIR]`.
Handler add_train_verb(CLI::App& app, HostContext& context);

// `mthrl eval RUN_DIR|CONFIG [--episodes N] [--env NAME] [--set KEY=VALUE]... [--out DIR]
// [--seed-base N] [--record N]`.
Handler add_eval_verb(CLI::App& app, HostContext& context);

// `mthrl sweep SWEEP [--out DIR] [--workers N] [--list | --index I | --aggregate]`.
Handler add_sweep_verb(CLI::App& app, HostContext& context);

// `mthrl view TRACE [-o OUT.html]`.
Handler add_view_verb(CLI::App& app, HostContext& context);

// `mthrl plot RUN_DIR|SWEEP_DIR [--out DIR] [--window N]`.
Handler add_plot_verb(CLI::App& app, HostContext& context);

// `mthrl tensorboard RUN_DIR|SWEEP_DIR [--out DIR]`.
Handler add_tensorboard_verb(CLI::App& app, HostContext& context);

// One subcommand per PluginCommand of the discovered plugins (e.g. `mthrl highway-replay`); the
// arguments after the verb are passed through untouched.
std::vector<std::pair<CLI::App*, Handler>> add_plugin_verbs(CLI::App& app, HostContext& context);

}  // namespace mthrl::host
