#pragma once
// The one exception type for bad configuration. what() is a single line:
//   configs/a.yaml:12:5: env.lanes: must be >= 1, got 0
// so a user can jump straight to the problem.

#include <stdexcept>
#include <string>

#include "mthrl/config/source.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

class MTHRL_API ConfigError : public std::runtime_error {
 public:
  // `key_path` is the full dotted path ("env.lanes"); it may be empty for file-level errors.
  ConfigError(SourceLocation where, std::string key_path, std::string message);

  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string message_;
};

}  // namespace mthrl
