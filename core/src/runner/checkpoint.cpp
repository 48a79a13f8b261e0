#include "mthrl/runner/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "crash_point.hpp"
#include "mthrl/hash/fnv1a.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::runner {
namespace {

constexpr std::string_view kMagic = "MTHRL-CK";
constexpr std::int64_t kFormat = 1;
constexpr std::size_t kFrame = 8 + 8 + 8;  // magic, payload size, checksum

// The header part: the format and the position, staged so that a load assigns them only once
// they all fit.
struct Header {
  TrainingPosition at;
  std::uint64_t config_hash = 0;

  void visit_state(rl::StateVisitor& v) {
    v.constant("format", kFormat);
    v.constant("config_hash", std::bit_cast<std::int64_t>(config_hash));
    v.integer("episode", at.episode);
    v.integer("total_steps", at.total_steps);
    v.real("wall_s", at.wall_s);
    v.integer("progress_rows", at.progress_rows);
    v.integer("eval_rows", at.eval_rows);
  }
};

void append_u64(std::string& out, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>(value >> (8 * i)));
}

std::uint64_t load_u64(std::string_view bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i)
    value |= std::uint64_t{static_cast<unsigned char>(bytes[i])} << (8 * i);
  return value;
}

template <typename Save>
void append_part(std::string& payload, Save&& save) {
  std::ostringstream bytes(std::ios::binary);
  save(bytes);
  const std::string part = std::move(bytes).str();
  append_u64(payload, part.size());
  payload += part;
}

// The state archives of a policy's saved state (every frame of it): DivergenceError at the first
// non-finite value.
void check_finite(const std::string& state, const char* level, const TrainingPosition& at) {
  std::istringstream in(state, std::ios::binary);
  while (in.peek() != std::char_traits<char>::eof()) {
    if (auto entry = rl::first_non_finite(in, fmt::format("{} state", level))) {
      throw DivergenceError(fmt::format(
          "the {} level diverged: its '{}' holds a non-finite value after training episode {}; "
          "no checkpoint written, the last good one is kept",
          level, *entry, at.episode));
    }
  }
}

std::filesystem::path checkpoint_path(const std::filesystem::path& dir, std::int64_t episode) {
  return dir / fmt::format("ckpt-{}.state", episode);
}

// The checkpoints in `dir`, newest first, by the episode in their name.
std::vector<std::pair<std::int64_t, std::filesystem::path>> checkpoints(
    const std::filesystem::path& dir) {
  std::vector<std::pair<std::int64_t, std::filesystem::path>> found;
  if (!std::filesystem::is_directory(dir)) return found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("ckpt-") || !name.ends_with(".state")) continue;
    const std::string digits = name.substr(5, name.size() - 5 - 6);
    if (digits.empty() || digits.size() > 18 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      continue;
    }
    found.emplace_back(std::stoll(digits), entry.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a > b; });
  return found;
}

// Half of `bytes` into the temporary file that write_file_atomically would use, then SIGKILL.
[[noreturn]] void crash_while_writing(const std::filesystem::path& path, std::string_view bytes) {
  std::string temp =
      (path.parent_path() / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd >= 0) {
    (void)!::write(fd, bytes.data(), bytes.size() / 2);
    ::fsync(fd);
  }
  crash_now();
}

// The payload of the file at `path`, after checking its frame and checksum.
std::string read_payload(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kFrame || std::string_view(bytes).substr(0, 8) != kMagic) {
    throw std::runtime_error("not a checkpoint (no MTHRL-CK header)");
  }
  const std::uint64_t size = load_u64(std::string_view(bytes).substr(8));
  if (size != bytes.size() - kFrame) {
    throw std::runtime_error(
        fmt::format("truncated: the header announces {} bytes of state, the "
                    "file holds {}",
                    size, bytes.size() - kFrame));
  }
  std::string payload = bytes.substr(16, size);
  if (hash::fnv1a(payload) != load_u64(std::string_view(bytes).substr(16 + size))) {
    throw std::runtime_error("checksum mismatch: the file is corrupt");
  }
  return payload;
}

// Splits the payload into its parts and loads each, in the order of write_checkpoint.
TrainingPosition load_payload(Runner& runner, std::uint64_t config_hash,
                              const std::string& payload) {
  std::size_t at = 0;
  const auto next_part = [&](const char* name) {
    if (payload.size() - at < 8) throw std::runtime_error(fmt::format("no {} part", name));
    const std::uint64_t size = load_u64(std::string_view(payload).substr(at));
    at += 8;
    if (size > payload.size() - at) throw std::runtime_error(fmt::format("{} part cut", name));
    std::istringstream part(payload.substr(at, size), std::ios::binary);
    at += size;
    return part;
  };
  const auto load = [&](const char* name, auto&& load_into) {
    std::istringstream part = next_part(name);
    load_into(part);
    if (part.peek() != std::char_traits<char>::eof()) {
      throw std::runtime_error(fmt::format("the {} part holds more than its state", name));
    }
  };
  Header header{.at = {}, .config_hash = config_hash};
  load("header", [&](std::istream& in) { rl::read_state(header, in, "checkpoint header"); });
  const Hierarchy& h = runner.hierarchy();
  load("runner", [&](std::istream& in) { runner.load_state(in); });
  if (h.high) load("high", [&](std::istream& in) { h.high->load_state(in); });
  load("low", [&](std::istream& in) { h.low->load_state(in); });
  if (h.safety) load("safety", [&](std::istream& in) { h.safety->load_state(in); });
  load("env", [&](std::istream& in) { h.env->load_state(in); });
  if (at != payload.size()) throw std::runtime_error("bytes after the last part");
  return header.at;
}

}  // namespace

void write_checkpoint(const Runner& runner, const TrainingPosition& at, std::uint64_t config_hash,
                      const std::filesystem::path& dir) {
  const Hierarchy& h = runner.hierarchy();
  std::string payload;
  Header header{.at = at, .config_hash = config_hash};
  append_part(payload, [&](std::ostream& out) { rl::write_state(header, out); });
  append_part(payload, [&](std::ostream& out) { runner.save_state(out); });
  const auto policy_part = [&](const Policy& policy, const char* level) {
    std::ostringstream bytes(std::ios::binary);
    policy.save_state(bytes);
    const std::string state = std::move(bytes).str();
    check_finite(state, level, at);
    append_u64(payload, state.size());
    payload += state;
  };
  if (h.high) policy_part(*h.high, "high");
  policy_part(*h.low, "low");
  if (h.safety) append_part(payload, [&](std::ostream& out) { h.safety->save_state(out); });
  append_part(payload, [&](std::ostream& out) { h.env->save_state(out); });

  std::string file(kMagic);
  append_u64(file, payload.size());
  file += payload;
  append_u64(file, hash::fnv1a(payload));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = checkpoint_path(dir, at.episode);
  if (crash_requested(fmt::format("checkpoint:{}", at.episode))) crash_while_writing(path, file);
  write_file_atomically(path, file);
  const auto kept = checkpoints(dir);
  for (std::size_t i = 2; i < kept.size(); ++i) std::filesystem::remove(kept[i].second);
}

std::optional<TrainingPosition> load_latest_checkpoint(
    Runner& runner, std::uint64_t config_hash, const std::filesystem::path& dir,
    const std::function<void(const std::string&)>& notice) {
  const auto found = checkpoints(dir);
  if (found.empty()) return std::nullopt;
  std::string first_error;
  for (std::size_t i = 0; i < found.size(); ++i) {
    const std::filesystem::path& path = found[i].second;
    try {
      return load_payload(runner, config_hash, read_payload(path));
    } catch (const std::exception& e) {
      const std::string error = fmt::format("{}: unusable checkpoint: {}", path.string(), e.what());
      if (first_error.empty()) first_error = error;
      if (notice && i + 1 < found.size()) {
        notice(
            fmt::format("{}; falling back to {}", error, found[i + 1].second.filename().string()));
      }
    }
  }
  throw std::runtime_error(found.size() == 1
                               ? first_error
                               : fmt::format("{} (and no older checkpoint loads)", first_error));
}

}  // namespace mthrl::runner
