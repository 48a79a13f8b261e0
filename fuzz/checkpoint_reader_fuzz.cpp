// libFuzzer target for the checkpoint reader (core/src/runner/checkpoint_file.hpp: the file's
// frame and parts) and the state archives in its parts (mthrl/rl/state_io.hpp over
// mthrl/nn/archive.hpp): the header part is loaded, every other part is read as state archives.
// An input is tried twice: as a whole file, and as a payload whose frame and checksum are right
// (so that mutations reach the parts instead of all failing the checksum).
// fuzz/corpus/checkpoint_reader/ holds a small real checkpoint, its payload and a cut one. The
// reader must accept or throw std::runtime_error (nn::ArchiveError is one); any other exception,
// crash, hang, allocation beyond the input's size or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "../core/src/runner/checkpoint_file.hpp"

namespace {

// What loading does with a payload, short of the runner's parts.
void read_parts(std::string_view payload) {
  try {
    mthrl::runner::PartReader parts(payload);
    std::istringstream header = parts.next("header");
    mthrl::runner::CheckpointHeader h;
    mthrl::rl::read_state(h, header, "header");
    while (!parts.at_end()) {
      std::istringstream part = parts.next("part");
      while (part.peek() != std::char_traits<char>::eof()) {
        (void)mthrl::rl::first_non_finite(part, "part");
      }
    }
  } catch (const std::runtime_error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    read_parts(mthrl::runner::unframe_checkpoint(bytes));
  } catch (const std::runtime_error&) {
  }
  const std::string framed = mthrl::runner::frame_checkpoint(bytes);
  if (mthrl::runner::unframe_checkpoint(framed) != bytes) __builtin_trap();
  read_parts(bytes);
  return 0;
}
