#pragma once
// Paths shared by the core's test suites: built fixtures, the host binary, scratch directories.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gtest/gtest.h"

namespace mthrl::testing {

inline std::filesystem::path binary_dir() { return MTHRL_BINARY_DIR; }
inline std::filesystem::path host_binary() { return binary_dir() / "bin" / "mthrl"; }
// build/tests/fixtures/<name>: one directory per fixture plugin case.
inline std::filesystem::path fixture_dir(const std::string& name) {
  return binary_dir() / "tests" / "fixtures" / name;
}

// A fresh, empty directory for the running test, below the system temp directory; `purpose`
// tells apart several directories of one test.
inline std::filesystem::path scratch_dir(const std::string& purpose = "files") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "mthrl_tests" /
                              (std::string(info->test_suite_name()) + "." + info->name()) / purpose;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_file(const std::filesystem::path& path,
                                        const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

// The whole file; empty when it cannot be read.
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mthrl::testing
