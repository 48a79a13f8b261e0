#pragma once
// Checkpoints: a versioned binary archive of named matrices and integers, written atomically.
//
//   nn::ArchiveWriter out;
//   out.add_parameters("actor", actor.parameters());        // entries "actor/layer0.weight", ...
//   out.write(run_dir / "policy.nnar");                      // temp file + fsync + rename
//
//   const auto in = nn::ArchiveReader::open(run_dir / "policy.nnar");
//   in.load_parameters("actor", actor.parameters());         // checks names and shapes first
//
// A round trip is bit-exact: values are stored as their raw IEEE-754 bytes. The state of a
// learner or env (optimiser moments, buffers, streams) is an archive too, written and read
// through its list of state fields (mthrl/rl/state_io.hpp).
//
// Format, version 1, all integers little-endian:
//   "MTHRL-NN"                      8-byte magic
//   u32 version, u32 entry count, u64 payload size (bytes of all entries)
//   entry*: u32 name length, name (UTF-8), u8 kind (1 float32, 2 float64, 3 int64),
//           u32 rows, u32 cols, rows*cols values (row-major; an int64 is 1x1)
//   u64 FNV-1a hash of every byte before it
//
// Every problem throws ArchiveError, whose message names the file and what is wrong: not an
// archive, a newer version, truncated (expected and actual sizes), checksum mismatch, a missing
// entry, an entry of another shape or type than the model's, an entry the model does not have.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/nn/parameter.hpp"

namespace mthrl::nn {

inline constexpr std::uint32_t kArchiveVersion = 1;

// what(): "nn archive '<source>': <reason>".
class MTHRL_API ArchiveError : public std::runtime_error {
 public:
  ArchiveError(std::string source, std::string reason);
  const std::string& source() const { return source_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string source_;
  std::string reason_;
};

class MTHRL_API ArchiveWriter {
 public:
  // Names must be unique (std::invalid_argument otherwise).
  template <typename T>
  void add_matrix(std::string name, ConstMatrixRef<T> value);
  void add_int(std::string name, std::int64_t value);
  // Each parameter p as "<group>/<p.name>".
  template <typename T>
  void add_parameters(std::string_view group, const ParameterList<T>& parameters);

  // The archive's bytes; write() stores them atomically (mthrl::write_file_atomically).
  std::string bytes() const;
  void write(const std::filesystem::path& path) const;

 private:
  void add_entry(std::string name, std::uint8_t kind, int rows, int cols, const void* data,
                 std::size_t size);

  std::string payload_;
  std::uint32_t count_ = 0;
  std::vector<std::string> names_;
};

class MTHRL_API ArchiveReader {
 public:
  // Reads and validates the whole file (magic, version, size, checksum, entry table).
  static ArchiveReader open(const std::filesystem::path& path);
  // The same for bytes in memory; `source` names them in errors.
  static ArchiveReader parse(std::string bytes, std::string source);

  bool contains(std::string_view name) const;
  std::vector<std::string> names() const;  // sorted
  // The first entry (in name order) that holds a NaN or an infinity, or nullopt: a diverged
  // network, as a checkpoint refuses to keep one.
  std::optional<std::string> first_non_finite() const;
  const std::string& source() const { return source_; }

  // Copies entry `name` into `out` (a matrix or a block of one), which must already have the
  // entry's shape: a checkpoint never changes a model's architecture.
  template <typename T>
  void read_matrix(std::string_view name, MatrixRef<T> out) const;
  std::int64_t read_int(std::string_view name) const;
  // Loads "<group>/<p.name>" into every p.value. All entries are checked before any value is
  // written, and an entry "<group>/..." that matches no parameter is an error too.
  template <typename T>
  void load_parameters(std::string_view group, const ParameterList<T>& parameters) const;

  // Throws ArchiveError unless entry `name` exists and holds a T matrix of shape rows x cols.
  template <typename T>
  void check_matrix(std::string_view name, Eigen::Index rows, Eigen::Index cols) const;
  // The shape of entry `name`; throws ArchiveError unless it exists and holds a T matrix.
  template <typename T>
  std::pair<Eigen::Index, Eigen::Index> matrix_shape(std::string_view name) const;

 private:
  struct Entry {
    std::uint8_t kind;
    int rows;
    int cols;
    std::size_t offset;  // of the values in bytes_
  };
  ArchiveReader(std::string bytes, std::string source);
  [[noreturn]] void fail(const std::string& reason) const;
  const Entry& find(std::string_view name) const;

  std::string bytes_;
  std::string source_;
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace mthrl::nn
