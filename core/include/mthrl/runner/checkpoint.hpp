#pragma once
// Checkpoints of a training run, from which `mthrl train --resume` continues bit-identically:
// everything that carries over from one training episode to the next, and, for one taken in the
// middle of an episode (a stop on a signal), that episode's progress too; one file per
// checkpoint, RUN_DIR/checkpoints/ckpt-<episodes done>.state.
//
//   write_checkpoint(runner, {.episode = 200, ...}, config_hash, run_dir / "checkpoints");
//   ...  // killed
//   std::optional<TrainingPosition> at = load_latest_checkpoint(runner, config_hash, dir, notice);
//
// File format, integers little-endian:
//   "MTHRL-CK"                8-byte magic
//   u64 payload size
//   payload: parts, each a u64 byte count and the bytes, in this order:
//     header   a state archive (rl/state_io.hpp): format version, the TrainingPosition, the
//              hash of the resolved config
//     runner   Runner::save_state (the safety clock, D^l rows observed, the Eq. 15 side data)
//     high     the high level's save_state (if there is a high level)
//     low      the low level's save_state
//     safety   the safety module's save_state (if there is one)
//     env      the env's save_state
//     episode  only in the middle of an episode: Runner::save_episode_state
//   u64 FNV-1a of the payload
//
// A file is written atomically (temporary, fsync, rename), so a crash leaves the previous
// checkpoints as they were and at most a temporary file, which loading ignores. The two newest
// checkpoints are kept: when the newest turns out corrupt (truncated, a flipped bit: the checksum
// tells), loading says so and falls back to the previous one.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "mthrl/export.hpp"
#include "mthrl/runner/runner.hpp"
#include "mthrl/runner/training_position.hpp"

namespace mthrl::runner {

// A checkpoint larger than this is refused unread (a full replay of a million rows is about 1 GB).
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{16} << 30;

// Writes ckpt-<episode>.state into `dir` (created if needed), then removes all but the two newest
// checkpoints. First checks every learned value of the policies: a NaN or an infinity throws
// DivergenceError naming the level, the entry and the episode, and writes nothing, so the last
// good checkpoint stays the newest. std::runtime_error naming the file when writing fails.
MTHRL_API void write_checkpoint(const Runner& runner, const TrainingPosition& at,
                                std::uint64_t config_hash, const std::filesystem::path& dir);

// Loads the newest usable checkpoint of `dir` into `runner` (its policies, safety module and env
// too) and returns its position; nullopt when `dir` holds no checkpoint. A checkpoint that does
// not load (corrupt, truncated, of another config) is reported through `notice`, one line naming
// the file and the reason and the older one tried next; once an older one loads, the newer ones
// are renamed to <name>.unusable (kept for inspection, never tried again). Throws
// std::runtime_error when there are checkpoints and none loads; `runner` may then be partly
// overwritten.
MTHRL_API std::optional<TrainingPosition> load_latest_checkpoint(
    Runner& runner, std::uint64_t config_hash, const std::filesystem::path& dir,
    const std::function<void(const std::string&)>& notice);

}  // namespace mthrl::runner
