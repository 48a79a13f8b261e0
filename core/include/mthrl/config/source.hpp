#pragma once
// Where a config value came from: a file position, or a --set argument on the command line.

#include <string>

#include "mthrl/export.hpp"

namespace mthrl {

struct SourceLocation {
  std::string file;  // a path, or "--set" for command-line overrides
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown

  // "configs/a.yaml:12:5", or "--set:1:7" (argument 1, column 7 of it).
  MTHRL_API std::string to_string() const;
};

}  // namespace mthrl
