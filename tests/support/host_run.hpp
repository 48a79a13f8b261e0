#pragma once
// Runs the built host binary `mthrl` as a user would, capturing its exit status and output.

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

extern char** environ;

namespace mthrl::testing {

struct HostRun {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string shell_quote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The path of configs/NAME.yaml in the source tree.
inline std::string shipped_config(const std::string& name) {
  return (std::filesystem::path(MTHRL_SOURCE_DIR) / "configs" / (name + ".yaml")).string();
}

// The lines of a text (an output, a CSV file), without their line breaks.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Runs `mthrl ARGS...` without MTHRL_PLUGIN_PATH, so that only the build's plugins (or the
// --plugin-dir arguments) are found; started by `launcher` when one is given (mpirun -n 2).
inline HostRun run_host(const std::vector<std::string>& args,
                        const std::vector<std::string>& launcher = {}) {
  auto dir = scratch_dir("host-output");
  std::string command = "env -u MTHRL_PLUGIN_PATH";
  for (const auto& arg : launcher) command += " " + shell_quote(arg);
  command += " " + shell_quote(host_binary().string());
  for (const auto& arg : args) command += " " + shell_quote(arg);
  command += fmt::format(" >{} 2>{}", shell_quote((dir / "out").string()),
                         shell_quote((dir / "err").string()));
  int raw = std::system(command.c_str());
  HostRun run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  run.out = read(dir / "out");
  run.err = read(dir / "err");
  return run;
}

// Starts `mthrl ARGS...` in a process group of its own (so that it can be killed with its
// children), stdout and stderr into `log`; -1 when it cannot start.
inline pid_t start_host(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> all = {host_binary().string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : all) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  return pid;
}

}  // namespace mthrl::testing
