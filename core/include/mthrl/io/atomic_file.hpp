#pragma once
// Crash-safe file output: the data goes to a temporary file in the same directory, is flushed to
// disk, and is renamed over the destination. A reader sees the old file or the new one, never a
// torn one; a failure leaves the old file intact and throws std::runtime_error naming the path
// and the reason.

#include <filesystem>
#include <string_view>

#include "mthrl/export.hpp"

namespace mthrl {

MTHRL_API void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace mthrl
