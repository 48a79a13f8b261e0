#pragma once
// The byte layout of a checkpoint file (runner/checkpoint.hpp), apart from what its parts hold:
//   "MTHRL-CK", u64 payload size, payload, u64 FNV-1a of the payload   (little-endian)
// and a payload of parts, each a u64 byte count and the bytes. Kept apart from the runner so that
// the reader can be fuzzed on its own (fuzz/checkpoint_reader_fuzz.cpp).

#include <bit>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "mthrl/rl/state_io.hpp"
#include "mthrl/runner/training_position.hpp"

namespace mthrl::runner {

// The first part: the format, the position, the config's fingerprint. Staged here so that a
// load assigns them only once they all fit.
struct CheckpointHeader {
  static constexpr std::int64_t kFormat = 2;  // 2: the best validation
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
    v.integer("best_episode", at.best_episode);
    v.real("best_tr", at.best_tr);
  }
};

// Appends one part to `payload`.
void append_part(std::string& payload, std::string_view part);
// The file's bytes for `payload`.
std::string frame_checkpoint(std::string_view payload);
// The payload of a file's `bytes`, after checking its magic, size and checksum; throws
// std::runtime_error saying which failed.
std::string unframe_checkpoint(std::string_view bytes);

// The parts of a payload, in order.
class PartReader {
 public:
  explicit PartReader(std::string_view payload) : payload_(payload) {}
  // The next part as a stream; std::runtime_error naming `name` when the payload has no whole
  // part left.
  std::istringstream next(const char* name);
  bool at_end() const { return at_ == payload_.size(); }
  // std::runtime_error when bytes follow the last part read.
  void finish() const;

 private:
  std::string_view payload_;
  std::size_t at_ = 0;
};

}  // namespace mthrl::runner
