#pragma once
// What `mthrl train` and `mthrl eval` share: a config composed and validated, its plugin
// objects made and wired into a Runner, and the run directory's small files. Every check that
// can fail on bad input runs here, before either verb writes anything.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/runner.hpp"

namespace mthrl::host {

struct PreparedRun {
  ExperimentConfig config;
  std::unique_ptr<runner::Runner> runner;
};

// Composes `file` with `overrides`, validates it, makes its plugins and the Runner. Throws
// ConfigError, PluginError or std::invalid_argument (the host's exit status 2).
PreparedRun prepare_run(const Registry& registry, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides);

// The run directory's identity file (RUN_DIR/run.yaml): the method's name (the config file's
// stem) and the config it was trained from.
void write_run_info(const std::filesystem::path& run_dir, const std::string& method,
                    const std::filesystem::path& config);
// The method's name from RUN_DIR/run.yaml; throws std::invalid_argument when `run_dir` is not a
// run directory (no run.yaml, config.yaml or model/).
std::string read_run_method(const std::filesystem::path& run_dir);
// The same from run.yaml alone: for the results of a run kept without its model (a results
// directory keeps logs and test files, not weights).
std::string read_recorded_method(const std::filesystem::path& run_dir);

// "runs/<stem>-<yyyymmdd-hhmmss>" for `config`, at the current local time.
std::filesystem::path default_run_dir(const std::filesystem::path& config);

}  // namespace mthrl::host
