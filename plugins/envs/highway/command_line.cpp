#include "command_line.hpp"

#include <iostream>
#include <stdexcept>

namespace highway {

bool parse_command_line(CLI::App& app, const std::string& command,
                        const std::vector<std::string>& args) {
  std::vector<const char*> argv{command.c_str()};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(command + ": " + e.what());
  }
  return true;
}

}  // namespace highway
