#include "mthrl/io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mthrl {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what) {
  throw std::runtime_error(
      fmt::format("{}: cannot write ({}: {})", path.string(), what, std::strerror(errno)));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  // The temporary lives next to the destination so that rename() stays within one filesystem.
  std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  std::string pattern = (dir / fmt::format(".{}.tmp.XXXXXX", path.filename().string())).string();
  int fd = ::mkstemp(pattern.data());
  if (fd < 0) fail(path, "create temporary file");
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      ::unlink(pattern.c_str());
      fail(path, "write");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(pattern.c_str());
    fail(path, "flush");
  }
  // mkstemp creates 0600; results should be readable like any other file.
  ::chmod(pattern.c_str(), 0644);
  if (::rename(pattern.c_str(), path.c_str()) != 0) {
    ::unlink(pattern.c_str());
    fail(path, "rename");
  }
}

}  // namespace mthrl
