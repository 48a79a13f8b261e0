#pragma once
// Binary policy state for Policy::save_state/load_state: everything a learner changes while it
// trains (networks, targets, optimiser moments, replay buffer, RNG streams, counters), as one
// nn archive (mthrl/nn/archive.hpp: named raw IEEE-754 matrices and int64s, FNV-1a checksum)
// framed for a stream:
//
//   void save_state(std::ostream& out) const override {
//     rl::StateWriter w;
//     w.archive().add_parameters("q", q_.parameters());
//     adam_->save_state(w.archive(), "q_adam");
//     buffer_.save_state(w, "replay");
//     w.add_rng("rng/explore", explore_);
//     w.add_int("observed", observed_);
//     w.write(out);
//   }
//   void load_state(std::istream& in) override {
//     const rl::StateReader r = rl::StateReader::read(in, "dqn state");
//     r.archive().load_parameters("q", q_.parameters());  ...
//   }
//
// Stream format: "MTHRL-ST", u64 little-endian byte count, the archive's bytes. Every problem
// (truncated stream, bad magic, checksum, missing entry, wrong shape) throws nn::ArchiveError
// naming `source` and what is wrong. Round trips are bit-exact.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

#include "mthrl/export.hpp"
#include "mthrl/nn/archive.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::rl {

class MTHRL_API StateWriter {
 public:
  nn::ArchiveWriter& archive() { return archive_; }

  void add_int(std::string name, std::int64_t value);
  void add_uint(std::string name, std::uint64_t value);  // the bits, as an int64
  void add_real(std::string name, double value);         // a 1x1 float64 matrix
  void add_rng(std::string name, const Rng& rng);        // "<name>/0".."<name>/3"

  void write(std::ostream& out) const;

 private:
  nn::ArchiveWriter archive_;
};

class MTHRL_API StateReader {
 public:
  // Reads one framed archive from the stream's current position.
  static StateReader read(std::istream& in, std::string source);

  const nn::ArchiveReader& archive() const { return archive_; }

  std::int64_t read_int(std::string_view name) const;
  std::uint64_t read_uint(std::string_view name) const;
  double read_real(std::string_view name) const;
  void read_rng(std::string_view name, Rng& rng) const;

 private:
  explicit StateReader(nn::ArchiveReader archive) : archive_(std::move(archive)) {}
  nn::ArchiveReader archive_;
};

}  // namespace mthrl::rl
