#pragma once
// Reading a whole input file with a size limit, so that no input can take unbounded memory: the
// size is checked before anything is read.

#include <cstddef>
#include <filesystem>
#include <string>

#include "mthrl/export.hpp"

namespace mthrl::io {

// The bytes of `path`. Throws std::runtime_error "<path>: <reason>" when it cannot be read, and
// "<path>: <n> bytes exceeds the limit of <max_bytes>" when it is larger.
MTHRL_API std::string read_file_bounded(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace mthrl::io
