#include "mthrl/config/error.hpp"

#include <fmt/format.h>

namespace mthrl {
namespace {

std::string one_line(const SourceLocation& where, const std::string& key_path,
                     const std::string& message) {
  std::string position = where.to_string();
  std::string prefix = position.empty() || key_path.empty()
                           ? position + key_path
                           : fmt::format("{}: {}", position, key_path);
  return prefix.empty() ? message : fmt::format("{}: {}", prefix, message);
}

}  // namespace

ConfigError::ConfigError(SourceLocation where, std::string key_path, std::string message)
    : std::runtime_error(one_line(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

}  // namespace mthrl
