#pragma once
// Runs this same `mthrl` executable as a child process: a sweep's runs are `mthrl train` and
// `mthrl eval` of their own, so that a run that crashes takes nothing else down with it. Also
// runs the helper programs the host drives (gnuplot).

#include <filesystem>
#include <string>
#include <vector>

namespace mthrl::host {

// Runs /proc/self/exe with `args` (argv[1]...), stdin from /dev/null, stdout and stderr appended
// to `log`, and waits for it. Returns its exit status, or 128 + the signal that killed it.
// Throws std::runtime_error when it cannot be started.
int run_self(const std::vector<std::string>& args, const std::filesystem::path& log);

// The same for another program, found on PATH (gnuplot for `mthrl plot`).
int run_program(const std::string& program, const std::vector<std::string>& args,
                const std::filesystem::path& log);

// Sends `signal` to every child that run_self() or run_program() is waiting on, and to every
// child they start from now on: how a sweep that is asked to stop passes the request on.
void signal_children(int signal);

}  // namespace mthrl::host
