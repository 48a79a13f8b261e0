#include "mthrl/config/source.hpp"

#include <fmt/format.h>

namespace mthrl {

std::string SourceLocation::to_string() const {
  if (line <= 0) return file;
  return fmt::format("{}:{}:{}", file, line, column);
}

}  // namespace mthrl
