#pragma once
// Parsing the arguments of the plugin's commands (highway-replay, export-highd).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace highway {

// Parses `args` (what follows `mthrl COMMAND`) into `app`. False when --help was asked for and
// printed: the command then returns 0. A parse error is std::invalid_argument naming the command
// (the host's bad input, exit status 2).
bool parse_command_line(CLI::App& app, const std::string& command,
                        const std::vector<std::string>& args);

}  // namespace highway
