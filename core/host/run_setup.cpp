#include "run_setup.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <ctime>
#include <fstream>
#include <stdexcept>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/yaml_tree.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "mthrl/runner/runner_options.hpp"

namespace mthrl::host {

PreparedRun prepare_run(const Registry& registry, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides) {
  PreparedRun run;
  run.config = validate_experiment(compose_config(file, overrides), registry);
  runner::Hierarchy hierarchy = runner::make_hierarchy(run.config, registry);
  runner::RunnerOptions options = runner::read_runner_options(run.config.runner);
  if (run.config.shaping) options.shaping = runner::read_shaping(*run.config.shaping);
  run.runner = std::make_unique<runner::Runner>(std::move(hierarchy), options);
  return run;
}

void write_run_info(const std::filesystem::path& run_dir, const std::string& method,
                    const std::filesystem::path& config) {
  write_file_atomically(run_dir / "run.yaml",
                        fmt::format("# Written by `mthrl train`; `mthrl eval` reads it.\n"
                                    "method: \"{}\"\nconfig: \"{}\"\n",
                                    method, config.generic_string()));
}

std::string read_run_method(const std::filesystem::path& run_dir) {
  for (const char* part : {"run.yaml", "config.yaml", "model"}) {
    if (!std::filesystem::exists(run_dir / part)) {
      throw std::invalid_argument(fmt::format(
          "{}: not a run directory (no {}); give a run directory of `mthrl train` or a config",
          run_dir.string(), part));
    }
  }
  return read_recorded_method(run_dir);
}

std::string read_recorded_method(const std::filesystem::path& run_dir) {
  const ConfigNode info = load_config(run_dir / "run.yaml");
  const ConfigNode* method = info.find("method");
  if (method == nullptr || !method->is_scalar()) {
    throw std::invalid_argument(fmt::format("{}: no method name", (run_dir / "run.yaml").string()));
  }
  return method->text();
}

std::filesystem::path default_run_dir(const std::filesystem::path& config) {
  const std::time_t now = std::time(nullptr);
  return std::filesystem::path("runs") /
         fmt::format("{}-{:%Y%m%d-%H%M%S}", config.stem().string(), fmt::localtime(now));
}

}  // namespace mthrl::host
