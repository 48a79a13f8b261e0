#include "mthrl/runner/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "checkpoint_file.hpp"
#include "crash_point.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/read_file.hpp"
#include "mthrl/rl/state_io.hpp"

namespace mthrl::runner {
namespace {

// What `save` writes onto a stream.
template <typename Save>
std::string saved(Save&& save) {
  std::ostringstream bytes(std::ios::binary);
  save(bytes);
  return std::move(bytes).str();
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
  return unframe_checkpoint(io::read_file_bounded(path, kMaxCheckpointBytes));
}

// Splits the payload into its parts and loads each, in the order of write_checkpoint.
TrainingPosition load_payload(Runner& runner, std::uint64_t config_hash,
                              const std::string& payload) {
  PartReader parts(payload);
  const auto load = [&](const char* name, auto&& load_into) {
    std::istringstream part = parts.next(name);
    load_into(part);
    if (part.peek() != std::char_traits<char>::eof()) {
      throw std::runtime_error(fmt::format("the {} part holds more than its state", name));
    }
  };
  CheckpointHeader header{.at = {}, .config_hash = config_hash};
  load("header", [&](std::istream& in) { rl::read_state(header, in, "checkpoint header"); });
  const Hierarchy& h = runner.hierarchy();
  load("runner", [&](std::istream& in) { runner.load_state(in); });
  if (h.high) load("high", [&](std::istream& in) { h.high->load_state(in); });
  load("low", [&](std::istream& in) { h.low->load_state(in); });
  if (h.safety) load("safety", [&](std::istream& in) { h.safety->load_state(in); });
  load("env", [&](std::istream& in) { h.env->load_state(in); });
  // Taken in the middle of an episode: that episode's progress, last.
  if (!parts.at_end()) load("episode", [&](std::istream& in) { runner.load_episode_state(in); });
  parts.finish();
  return header.at;
}

}  // namespace

void write_checkpoint(const Runner& runner, const TrainingPosition& at, std::uint64_t config_hash,
                      const std::filesystem::path& dir) {
  const Hierarchy& h = runner.hierarchy();
  std::string payload;
  CheckpointHeader header{.at = at, .config_hash = config_hash};
  append_part(payload, saved([&](std::ostream& out) { rl::write_state(header, out); }));
  append_part(payload, saved([&](std::ostream& out) { runner.save_state(out); }));
  const auto policy_part = [&](const Policy& policy, const char* level) {
    const std::string state = saved([&](std::ostream& out) { policy.save_state(out); });
    check_finite(state, level, at);
    append_part(payload, state);
  };
  if (h.high) policy_part(*h.high, "high");
  policy_part(*h.low, "low");
  if (h.safety) {
    append_part(payload, saved([&](std::ostream& out) { h.safety->save_state(out); }));
  }
  append_part(payload, saved([&](std::ostream& out) { h.env->save_state(out); }));
  if (runner.in_episode()) {
    append_part(payload, saved([&](std::ostream& out) { runner.save_episode_state(out); }));
  }
  const std::string file = frame_checkpoint(payload);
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
      const TrainingPosition at = load_payload(runner, config_hash, read_payload(path));
      // The newer ones that did not load stay for inspection, out of the way of later runs.
      for (std::size_t newer = 0; newer < i; ++newer) {
        std::filesystem::path unusable = found[newer].second;
        std::filesystem::rename(found[newer].second, unusable += ".unusable");
      }
      return at;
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
