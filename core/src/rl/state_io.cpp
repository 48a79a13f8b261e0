#include "mthrl/rl/state_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <istream>
#include <ostream>
#include <utility>

namespace mthrl::rl {

namespace {

constexpr std::string_view kMagic = "MTHRL-ST";

std::string rng_word(std::string_view path, int i) { return fmt::format("{}/{}", path, i); }

template <typename T>
nn::ConstMatrixMap<T> as_row(const std::vector<T>& values) {
  return {values.data(), 1, static_cast<Eigen::Index>(values.size())};
}

}  // namespace

// ---- StateVisitor ----

std::string StateVisitor::path(std::string_view name) const { return prefix_ + std::string(name); }

std::string StateVisitor::path_in(std::string_view group, std::string_view name) {
  return fmt::format("{}/{}", group, name);
}

// ---- StateSaver ----

void StateSaver::integer(std::string_view name, std::int64_t& value, std::int64_t, std::int64_t) {
  archive_.add_int(path(name), value);
}

void StateSaver::integer(std::string_view name, int& value, int, int) {
  archive_.add_int(path(name), value);
}

void StateSaver::flag(std::string_view name, bool& value) {
  archive_.add_int(path(name), value ? 1 : 0);
}

void StateSaver::real(std::string_view name, double& value) {
  archive_.add_matrix<double>(path(name), nn::ConstMatrixMap<double>(&value, 1, 1));
}

void StateSaver::rng(std::string_view name, Rng& rng) {
  for (int i = 0; i < 4; ++i) {
    archive_.add_int(rng_word(path(name), i), std::bit_cast<std::int64_t>(rng.state()[i]));
  }
}

void StateSaver::matrix(std::string_view name, nn::MatrixR<float>& value) {
  archive_.add_matrix<float>(path(name), value);
}

void StateSaver::matrix(std::string_view name, nn::MatrixR<double>& value) {
  archive_.add_matrix<double>(path(name), value);
}

void StateSaver::values(std::string_view name, std::vector<float>& values) {
  archive_.add_matrix<float>(path(name), as_row(values));
}

void StateSaver::values(std::string_view name, std::vector<double>& values) {
  archive_.add_matrix<double>(path(name), as_row(values));
}

void StateSaver::rows(std::string_view name, nn::Matrix& storage, std::int64_t& filled) {
  archive_.add_matrix<float>(path(name), storage.topRows(filled));
}

void StateSaver::rows(std::string_view name, nn::Matrix& storage, int& filled) {
  archive_.add_matrix<float>(path(name), storage.topRows(filled));
}

void StateSaver::table(std::string_view name, nn::MatrixR<double>& value) {
  archive_.add_matrix<double>(path(name), value);
}

void StateSaver::constant(std::string_view name, std::int64_t value) {
  archive_.add_int(path(name), value);
}

void StateSaver::write(std::ostream& out) const {
  const std::string bytes = archive_.bytes();
  const std::uint64_t size = bytes.size();
  unsigned char size_le[8];
  for (int i = 0; i < 8; ++i) size_le[i] = static_cast<unsigned char>(size >> (8 * i));
  out.write(kMagic.data(), kMagic.size());
  out.write(reinterpret_cast<const char*>(size_le), 8);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// ---- StateLoader ----

namespace {

nn::ArchiveReader read_framed(std::istream& in, std::string source) {
  char magic[8];
  unsigned char size_le[8];
  if (!in.read(magic, 8) || std::string_view(magic, 8) != kMagic) {
    throw nn::ArchiveError(source, "not a state stream (no MTHRL-ST header)");
  }
  if (!in.read(reinterpret_cast<char*>(size_le), 8)) {
    throw nn::ArchiveError(source, "truncated state header");
  }
  std::uint64_t size = 0;
  for (int i = 0; i < 8; ++i) size |= static_cast<std::uint64_t>(size_le[i]) << (8 * i);
  // Read in pieces, so that a corrupt byte count fails on the stream's end, not on allocation.
  std::string bytes;
  char chunk[1 << 16];
  while (bytes.size() < size) {
    const std::uint64_t want = std::min<std::uint64_t>(sizeof chunk, size - bytes.size());
    in.read(chunk, static_cast<std::streamsize>(want));
    bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (!in) {
      throw nn::ArchiveError(
          source, fmt::format("truncated state: expected {} bytes, got {}", size, bytes.size()));
    }
  }
  return nn::ArchiveReader::parse(std::move(bytes), std::move(source));
}

}  // namespace

StateLoader StateLoader::read(std::istream& in, std::string source) {
  return StateLoader(read_framed(in, std::move(source)));
}

std::optional<std::string> first_non_finite(std::istream& in, std::string source) {
  return read_framed(in, std::move(source)).first_non_finite();
}

void StateLoader::fail(const std::string& reason) const {
  throw nn::ArchiveError(archive_.source(), reason);
}

std::string StateLoader::visit(std::string_view name) {
  std::string p = path(name);
  visited_.insert(p);
  return p;
}

std::int64_t StateLoader::checked_integer(const std::string& path, std::int64_t min,
                                          std::int64_t max) {
  const std::int64_t value = archive_.read_int(path);
  if (value < min || value > max) {
    fail(fmt::format("entry '{}' = {} is outside [{}, {}]", path, value, min, max));
  }
  return value;
}

void StateLoader::integer(std::string_view name, std::int64_t& value, std::int64_t min,
                          std::int64_t max) {
  const std::int64_t staged = checked_integer(visit(name), min, max);
  commits_.emplace_back([&value, staged] { value = staged; });
}

void StateLoader::integer(std::string_view name, int& value, int min, int max) {
  const auto staged = static_cast<int>(checked_integer(visit(name), min, max));
  commits_.emplace_back([&value, staged] { value = staged; });
}

void StateLoader::flag(std::string_view name, bool& value) {
  const bool staged = checked_integer(visit(name), 0, 1) == 1;
  commits_.emplace_back([&value, staged] { value = staged; });
}

void StateLoader::real(std::string_view name, double& value) {
  nn::MatrixR<double> entry(1, 1);
  archive_.read_matrix<double>(visit(name), entry);
  commits_.emplace_back([&value, staged = entry(0, 0)] { value = staged; });
}

void StateLoader::rng(std::string_view name, Rng& rng) {
  const std::string p = path(name);
  Rng::State staged;
  for (int i = 0; i < 4; ++i) {
    staged[static_cast<std::size_t>(i)] =
        std::bit_cast<std::uint64_t>(archive_.read_int(visit(rng_word(name, i))));
  }
  if (std::all_of(staged.begin(), staged.end(), [](std::uint64_t w) { return w == 0; })) {
    fail(fmt::format("random generator '{}' has the all-zero state", p));
  }
  commits_.emplace_back([&rng, staged] { rng.set_state(staged); });
}

template <typename T>
void StateLoader::stage_matrix(std::string_view name, nn::MatrixR<T>& value) {
  std::string p = visit(name);
  archive_.check_matrix<T>(p, value.rows(), value.cols());
  // The entry was checked; the copy into storage of its shape cannot fail.
  commits_.emplace_back([this, p = std::move(p), &value] { archive_.read_matrix<T>(p, value); });
}

void StateLoader::matrix(std::string_view name, nn::MatrixR<float>& value) {
  stage_matrix(name, value);
}

void StateLoader::matrix(std::string_view name, nn::MatrixR<double>& value) {
  stage_matrix(name, value);
}

template <typename T>
void StateLoader::stage_values(std::string_view name, std::vector<T>& values) {
  nn::MatrixR<T> staged(1, static_cast<Eigen::Index>(values.size()));
  archive_.read_matrix<T>(visit(name), staged);
  commits_.emplace_back([&values, staged = std::move(staged)] {
    std::copy(staged.data(), staged.data() + staged.size(), values.begin());
  });
}

void StateLoader::values(std::string_view name, std::vector<float>& values) {
  stage_values(name, values);
}

void StateLoader::values(std::string_view name, std::vector<double>& values) {
  stage_values(name, values);
}

template <typename Count>
void StateLoader::stage_rows(std::string_view name, nn::Matrix& storage, Count& filled) {
  std::string p = visit(name);
  const auto [rows, cols] = archive_.matrix_shape<float>(p);
  if (cols != storage.cols() || rows > storage.rows()) {
    fail(fmt::format("entry '{}' is {}x{}, this buffer holds at most {} rows of {} columns", p,
                     rows, cols, storage.rows(), storage.cols()));
  }
  const auto [count, first] = row_counts_.emplace(&filled, rows);
  if (!first && count->second != rows) {
    fail(fmt::format("entry '{}' has {} rows, another part of the same buffer has {}", p, rows,
                     count->second));
  }
  commits_.emplace_back([this, p = std::move(p), &storage, &filled, rows = rows] {
    archive_.read_matrix<float>(p, storage.topRows(rows));
    filled = static_cast<Count>(rows);
  });
}

void StateLoader::rows(std::string_view name, nn::Matrix& storage, std::int64_t& filled) {
  stage_rows(name, storage, filled);
}

void StateLoader::rows(std::string_view name, nn::Matrix& storage, int& filled) {
  stage_rows(name, storage, filled);
}

void StateLoader::table(std::string_view name, nn::MatrixR<double>& value) {
  const std::string p = visit(name);
  const auto [rows, cols] = archive_.matrix_shape<double>(p);
  if (cols != value.cols()) {
    fail(fmt::format("entry '{}' has {} columns, expected {}", p, cols, value.cols()));
  }
  nn::MatrixR<double> staged(rows, cols);
  archive_.read_matrix<double>(p, staged);
  commits_.emplace_back([&value, staged = std::move(staged)]() mutable { value.swap(staged); });
}

void StateLoader::constant(std::string_view name, std::int64_t value) {
  const std::string p = visit(name);
  const std::int64_t saved = archive_.read_int(p);
  if (saved != value) {
    fail(fmt::format("entry '{}' is {} in the state, {} in this object", p, saved, value));
  }
}

void StateLoader::commit() {
  for (const std::string& name : archive_.names()) {
    if (!visited_.contains(name)) {
      fail(fmt::format("entry '{}' is no field of this object's state", name));
    }
  }
  for (const std::function<void()>& assign : commits_) assign();
  commits_.clear();
}

}  // namespace mthrl::rl
