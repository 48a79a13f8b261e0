#pragma once
// A registry holding only the fixture policy plugin (keys of every type), and a helper that
// validates a config file written for the test and returns the error it raises.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "support/test_paths.hpp"

namespace mthrl::testing {

class ConfigTest : public ::testing::Test {
 protected:
  ConfigTest()
      : registry_(Registry::Options{.plugin_dirs = {fixture_dir("good")},
                                    .use_environment = false,
                                    .use_default_dir = false}) {
    registry_.discover();
    dir_ = scratch_dir();
  }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    return write_file(dir_ / name, text);
  }

  ExperimentConfig validate(const std::filesystem::path& file,
                            const std::vector<std::string>& overrides = {}) {
    return validate_experiment(compose_config(file, overrides), registry_);
  }

  // The error that validating `file` raises; fails the test if there is none.
  ConfigError error_of(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {}) {
    try {
      validate(file, overrides);
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << file << " was accepted";
    return ConfigError({}, "", "");
  }

  // The error of a one-file config with this text, as "line:column: key.path: message".
  std::string error_at(const std::string& text, const std::vector<std::string>& overrides = {}) {
    ConfigError e = error_of(write("config.yaml", text), overrides);
    return fmt::format("{}:{}: {}: {}", e.where().line, e.where().column, e.key_path(),
                       e.message());
  }

  Registry registry_;
  std::filesystem::path dir_;
};

}  // namespace mthrl::testing
