#include "checkpoint_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "mthrl/hash/fnv1a.hpp"

namespace mthrl::runner {
namespace {

constexpr std::string_view kMagic = "MTHRL-CK";
constexpr std::size_t kFrame = 8 + 8 + 8;  // magic, payload size, checksum

void append_u64(std::string& out, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>(value >> (8 * i)));
}

std::uint64_t load_u64(std::string_view bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) {
    value |= std::uint64_t{static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)])}
             << (8 * i);
  }
  return value;
}

}  // namespace

void append_part(std::string& payload, std::string_view part) {
  append_u64(payload, part.size());
  payload += part;
}

std::string frame_checkpoint(std::string_view payload) {
  std::string file(kMagic);
  append_u64(file, payload.size());
  file += payload;
  append_u64(file, hash::fnv1a(payload));
  return file;
}

std::string unframe_checkpoint(std::string_view bytes) {
  if (bytes.size() < kFrame || bytes.substr(0, 8) != kMagic) {
    throw std::runtime_error("not a checkpoint (no MTHRL-CK header)");
  }
  const std::uint64_t size = load_u64(bytes.substr(8));
  if (size != bytes.size() - kFrame) {
    throw std::runtime_error(
        fmt::format("truncated: the header announces {} bytes of state, the file holds {}", size,
                    bytes.size() - kFrame));
  }
  const std::string_view payload = bytes.substr(16, size);
  if (hash::fnv1a(payload) != load_u64(bytes.substr(16 + size))) {
    throw std::runtime_error("checksum mismatch: the file is corrupt");
  }
  return std::string(payload);
}

std::istringstream PartReader::next(const char* name) {
  if (payload_.size() - at_ < 8) throw std::runtime_error(fmt::format("no {} part", name));
  const std::uint64_t size = load_u64(payload_.substr(at_));
  at_ += 8;
  if (size > payload_.size() - at_) throw std::runtime_error(fmt::format("{} part cut", name));
  std::istringstream part(std::string(payload_.substr(at_, size)), std::ios::binary);
  at_ += size;
  return part;
}

void PartReader::finish() const {
  if (at_ != payload_.size()) throw std::runtime_error("bytes after the last part");
}

}  // namespace mthrl::runner
