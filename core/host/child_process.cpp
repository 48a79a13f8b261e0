#include "child_process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>

extern char** environ;

namespace mthrl::host {
namespace {

// posix_spawn_file_actions_t, released on every path.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

// The children being waited on, and the signal that every child gets once signal_children ran.
struct Children {
  std::mutex mutex;
  std::set<pid_t> running;
  int signal = 0;
};

Children& children() {
  static Children c;
  return c;
}

// Starts `program` (looked up on PATH when search_path) as `name` with `args`, and waits for it.
int spawn_and_wait(const char* program, bool search_path, std::string name,
                   const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<char*> argv;
  argv.push_back(name.data());
  std::vector<std::string> copies = args;
  for (std::string& arg : copies) argv.push_back(arg.data());
  argv.push_back(nullptr);

  FileActions actions;
  const std::string log_path = log.string();
  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  {
    // Spawned and registered at once, so that signal_children() never misses a child.
    const std::lock_guard lock(children().mutex);
    const int error =
        search_path ? posix_spawnp(&pid, program, actions.get(), nullptr, argv.data(), environ)
                    : posix_spawn(&pid, program, actions.get(), nullptr, argv.data(), environ);
    if (error != 0) {
      throw std::runtime_error(fmt::format("cannot start {}: {}", name, std::strerror(error)));
    }
    children().running.insert(pid);
    if (children().signal != 0) ::kill(pid, children().signal);
  }
  int status = 0;
  int waited = 0;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  {
    const std::lock_guard lock(children().mutex);
    children().running.erase(pid);
  }
  if (waited < 0) throw std::runtime_error(fmt::format("waitpid: {}", std::strerror(errno)));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

int run_self(const std::vector<std::string>& args, const std::filesystem::path& log) {
  return spawn_and_wait("/proc/self/exe", false, "mthrl", args, log);
}

int run_program(const std::string& program, const std::vector<std::string>& args,
                const std::filesystem::path& log) {
  return spawn_and_wait(program.c_str(), true, program, args, log);
}

void signal_children(int signal) {
  const std::lock_guard lock(children().mutex);
  children().signal = signal;
  for (const pid_t pid : children().running) ::kill(pid, signal);
}

}  // namespace mthrl::host
