#pragma once
// Binary state for save_state/load_state (Policy, Env and every piece they are built from):
// everything that changes while a learner trains or an env runs (networks, targets, optimiser
// moments, buffers, RNG streams, counters).
//
// An object lists its fields ONCE, in visit_state(), and the same list both saves and loads, so
// the two cannot drift apart:
//
//   void DqnPolicy::visit_state(rl::StateVisitor& v) {
//     v.parameters("q", q_->parameters());        // "q/layer0.weight", ...
//     v.object("adam", *adam_);                   // adam_->visit_state(v) under "adam/"
//     v.object("experience", *experience_);
//     v.rng("rng/explore", explore_);
//     v.integer("updates", updates_);             // a count: at least 0
//   }
//   void DqnPolicy::save_state(std::ostream& out) const { rl::write_state(*this, out); }
//   void DqnPolicy::load_state(std::istream& in) { rl::read_state(*this, in, "dqn state"); }
//
// Loading is transactional. read_state first walks the whole list and checks every field
// against the stream (present, of the object's type and shape, in range, the build-time
// constants equal) and that the stream holds no entry the object does not know; only then does
// it assign them all, by copies into storage of the right size and plain assignments, which do
// not fail. A load that throws leaves the object exactly as it was.
//
// Stream format: "MTHRL-ST", u64 little-endian byte count, an nn archive (nn/archive.hpp: named
// raw IEEE-754 matrices and int64s, FNV-1a checksum) of the fields by their path. Every problem
// (truncated stream, bad magic, checksum, missing or unknown entry, wrong type or shape, a value
// out of range) throws nn::ArchiveError naming the source and what is wrong. Round trips are
// bit-exact.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/nn/archive.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/nn/parameter.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::rl {

// The field kinds an object's visit_state() can list. A field's path is the names of the
// enclosing object() calls and its own name, joined by '/'.
class MTHRL_API StateVisitor {
 public:
  static constexpr std::int64_t kNoLimit = std::numeric_limits<std::int64_t>::max();

  virtual ~StateVisitor() = default;

  // An integer in [min, max] (by default a count: at least 0).
  virtual void integer(std::string_view name, std::int64_t& value, std::int64_t min = 0,
                       std::int64_t max = kNoLimit) = 0;
  virtual void integer(std::string_view name, int& value, int min = 0,
                       int max = std::numeric_limits<int>::max()) = 0;
  virtual void flag(std::string_view name, bool& value) = 0;
  virtual void real(std::string_view name, double& value) = 0;
  // All four words of the generator's state (never all zero).
  virtual void rng(std::string_view name, Rng& rng) = 0;
  // A matrix or vector whose shape the object fixed when it was built.
  virtual void matrix(std::string_view name, nn::MatrixR<float>& value) = 0;
  virtual void matrix(std::string_view name, nn::MatrixR<double>& value) = 0;
  virtual void values(std::string_view name, std::vector<float>& values) = 0;
  virtual void values(std::string_view name, std::vector<double>& values) = 0;
  // The first `filled` rows of `storage` (a buffer's filled part). The saved row count becomes
  // `filled`; it must not exceed storage.rows(). Rows past it are not stored, nor changed.
  // Several rows() fields may share one `filled` (columns of one buffer): their counts agree.
  virtual void rows(std::string_view name, nn::Matrix& storage, std::int64_t& filled) = 0;
  virtual void rows(std::string_view name, nn::Matrix& storage, int& filled) = 0;
  // A table of any row count and `value`'s column count (e.g. one row per vehicle).
  virtual void table(std::string_view name, nn::MatrixR<double>& value) = 0;
  // A value the object was built with (a capacity, a lane count): saved, and a state saved
  // with another value does not load.
  virtual void constant(std::string_view name, std::int64_t value) = 0;

  // Each parameter p as the matrix "<group>/<p.name>".
  template <typename T>
  void parameters(std::string_view group, const nn::ParameterList<T>& parameters) {
    for (nn::BasicParameter<T>* p : parameters) matrix(path_in(group, p->name), p->value);
  }
  // The fields of `part` (anything with visit_state(StateVisitor&)) under "<name>/".
  template <typename Part>
  void object(std::string_view name, Part& part) {
    const std::size_t outer = prefix_.size();
    prefix_.append(name).push_back('/');
    part.visit_state(*this);
    prefix_.resize(outer);
  }

 protected:
  // The path of field `name` of the object being visited.
  std::string path(std::string_view name) const;

 private:
  static std::string path_in(std::string_view group, std::string_view name);
  std::string prefix_;
};

// Collects the fields into an archive; write() frames it onto a stream.
class MTHRL_API StateSaver final : public StateVisitor {
 public:
  void integer(std::string_view name, std::int64_t& value, std::int64_t min,
               std::int64_t max) override;
  void integer(std::string_view name, int& value, int min, int max) override;
  void flag(std::string_view name, bool& value) override;
  void real(std::string_view name, double& value) override;
  void rng(std::string_view name, Rng& rng) override;
  void matrix(std::string_view name, nn::MatrixR<float>& value) override;
  void matrix(std::string_view name, nn::MatrixR<double>& value) override;
  void values(std::string_view name, std::vector<float>& values) override;
  void values(std::string_view name, std::vector<double>& values) override;
  void rows(std::string_view name, nn::Matrix& storage, std::int64_t& filled) override;
  void rows(std::string_view name, nn::Matrix& storage, int& filled) override;
  void table(std::string_view name, nn::MatrixR<double>& value) override;
  void constant(std::string_view name, std::int64_t value) override;

  void write(std::ostream& out) const;

 private:
  nn::ArchiveWriter archive_;
};

// Checks every field against one framed archive and stages its assignment; commit() makes them
// all, after checking that the archive held nothing the object did not visit.
class MTHRL_API StateLoader final : public StateVisitor {
 public:
  // Reads one framed archive from the stream's current position; `source` names it in errors.
  static StateLoader read(std::istream& in, std::string source);
  // The staged assignments point into this loader: it stays where it was made.
  StateLoader(const StateLoader&) = delete;
  StateLoader& operator=(const StateLoader&) = delete;

  void integer(std::string_view name, std::int64_t& value, std::int64_t min,
               std::int64_t max) override;
  void integer(std::string_view name, int& value, int min, int max) override;
  void flag(std::string_view name, bool& value) override;
  void real(std::string_view name, double& value) override;
  void rng(std::string_view name, Rng& rng) override;
  void matrix(std::string_view name, nn::MatrixR<float>& value) override;
  void matrix(std::string_view name, nn::MatrixR<double>& value) override;
  void values(std::string_view name, std::vector<float>& values) override;
  void values(std::string_view name, std::vector<double>& values) override;
  void rows(std::string_view name, nn::Matrix& storage, std::int64_t& filled) override;
  void rows(std::string_view name, nn::Matrix& storage, int& filled) override;
  void table(std::string_view name, nn::MatrixR<double>& value) override;
  void constant(std::string_view name, std::int64_t value) override;

  // Throws nn::ArchiveError for an entry no field visited; otherwise assigns every field.
  void commit();

 private:
  explicit StateLoader(nn::ArchiveReader archive) : archive_(std::move(archive)) {}
  // The path of `name`, marked as visited.
  std::string visit(std::string_view name);
  [[noreturn]] void fail(const std::string& reason) const;
  std::int64_t checked_integer(const std::string& path, std::int64_t min, std::int64_t max);
  template <typename T>
  void stage_matrix(std::string_view name, nn::MatrixR<T>& value);
  template <typename T>
  void stage_values(std::string_view name, std::vector<T>& values);
  template <typename Count>
  void stage_rows(std::string_view name, nn::Matrix& storage, Count& filled);

  nn::ArchiveReader archive_;
  std::set<std::string, std::less<>> visited_;
  std::map<const void*, Eigen::Index> row_counts_;  // staged, by the `filled` they go to
  std::vector<std::function<void()>> commits_;      // each a copy or assignment that cannot fail
};

// Reads one framed archive (what write_state wrote) without loading it anywhere: the first of
// its entries that holds a NaN or an infinity (nn::ArchiveReader::first_non_finite), or nullopt.
// Throws nn::ArchiveError naming `source` for a stream that is not one.
MTHRL_API std::optional<std::string> first_non_finite(std::istream& in, std::string source);

// Writes `object`'s fields (its visit_state()) as one framed archive.
template <typename T>
void write_state(const T& object, std::ostream& out) {
  StateSaver saver;
  const_cast<T&>(object).visit_state(saver);  // a saver only reads the fields it is given
  saver.write(out);
}

// Loads what write_state wrote into `object`, all or nothing; errors name `source`.
template <typename T>
void read_state(T& object, std::istream& in, std::string source) {
  StateLoader loader = StateLoader::read(in, std::move(source));
  object.visit_state(loader);
  loader.commit();
}

}  // namespace mthrl::rl
