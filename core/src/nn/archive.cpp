#include "mthrl/nn/archive.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "mthrl/hash/fnv1a.hpp"
#include "mthrl/io/atomic_file.hpp"

namespace mthrl::nn {
namespace {

// Values are written as their in-memory bytes, which the format defines as little-endian.
static_assert(std::endian::native == std::endian::little, "nn archives assume little-endian");

constexpr char kMagic[8] = {'M', 'T', 'H', 'R', 'L', '-', 'N', 'N'};
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8;
constexpr std::size_t kChecksumSize = 8;
constexpr std::uint8_t kFloat32 = 1;
constexpr std::uint8_t kFloat64 = 2;
constexpr std::uint8_t kInt64 = 3;

template <typename T>
constexpr std::uint8_t kind_of() {
  return std::is_same_v<T, float> ? kFloat32 : kFloat64;
}

const char* kind_name(std::uint8_t kind) {
  switch (kind) {
    case kFloat32:
      return "float32";
    case kFloat64:
      return "float64";
    case kInt64:
      return "int64";
  }
  return "unknown";
}

std::size_t element_size(std::uint8_t kind) { return kind == kFloat32 ? 4 : 8; }

template <typename U>
void append(std::string& out, U value) {
  char raw[sizeof(U)];
  std::memcpy(raw, &value, sizeof(U));
  out.append(raw, sizeof(U));
}

template <typename U>
U load(const std::string& bytes, std::size_t offset) {
  U value;
  std::memcpy(&value, bytes.data() + offset, sizeof(U));
  return value;
}

std::string shape(int rows, int cols) { return fmt::format("{}x{}", rows, cols); }

}  // namespace

ArchiveError::ArchiveError(std::string source, std::string reason)
    : std::runtime_error(fmt::format("nn archive '{}': {}", source, reason)),
      source_(std::move(source)),
      reason_(std::move(reason)) {}

// ---- Writer ----

void ArchiveWriter::add_entry(std::string name, std::uint8_t kind, int rows, int cols,
                              const void* data, std::size_t size) {
  if (std::find(names_.begin(), names_.end(), name) != names_.end()) {
    throw std::invalid_argument(fmt::format("nn::ArchiveWriter: duplicate entry '{}'", name));
  }
  append(payload_, static_cast<std::uint32_t>(name.size()));
  payload_ += name;
  append(payload_, kind);
  append(payload_, static_cast<std::uint32_t>(rows));
  append(payload_, static_cast<std::uint32_t>(cols));
  payload_.append(static_cast<const char*>(data), size);
  names_.push_back(std::move(name));
  ++count_;
}

template <typename T>
void ArchiveWriter::add_matrix(std::string name, ConstMatrixRef<T> value) {
  // A Ref may have an outer stride; copy into a contiguous row-major buffer first.
  const MatrixR<T> dense = value;
  add_entry(std::move(name), kind_of<T>(), static_cast<int>(dense.rows()),
            static_cast<int>(dense.cols()), dense.data(), sizeof(T) * dense.size());
}

void ArchiveWriter::add_int(std::string name, std::int64_t value) {
  add_entry(std::move(name), kInt64, 1, 1, &value, sizeof value);
}

template <typename T>
void ArchiveWriter::add_parameters(std::string_view group, const ParameterList<T>& parameters) {
  for (const BasicParameter<T>* p : parameters) {
    add_matrix<T>(fmt::format("{}/{}", group, p->name), p->value);
  }
}

std::string ArchiveWriter::bytes() const {
  std::string out(kMagic, sizeof kMagic);
  append(out, kArchiveVersion);
  append(out, count_);
  append(out, static_cast<std::uint64_t>(payload_.size()));
  out += payload_;
  append(out, hash::fnv1a(out));
  return out;
}

void ArchiveWriter::write(const std::filesystem::path& path) const {
  write_file_atomically(path, bytes());
}

// ---- Reader ----

ArchiveReader ArchiveReader::open(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ArchiveError(path.string(), "cannot open the file");
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw ArchiveError(path.string(), "read error");
  return ArchiveReader(std::move(bytes), path.string());
}

ArchiveReader ArchiveReader::parse(std::string bytes, std::string source) {
  return ArchiveReader(std::move(bytes), std::move(source));
}

void ArchiveReader::fail(const std::string& reason) const { throw ArchiveError(source_, reason); }

ArchiveReader::ArchiveReader(std::string bytes, std::string source)
    : bytes_(std::move(bytes)), source_(std::move(source)) {
  const std::size_t size = bytes_.size();
  if (size < sizeof kMagic || std::memcmp(bytes_.data(), kMagic, sizeof kMagic) != 0) {
    fail("not an nn archive (bad magic bytes)");
  }
  if (size < kHeaderSize + kChecksumSize) {
    fail(fmt::format("truncated: {} bytes, shorter than the {}-byte header and checksum", size,
                     kHeaderSize + kChecksumSize));
  }
  const auto version = load<std::uint32_t>(bytes_, 8);
  if (version != kArchiveVersion) {
    fail(fmt::format("unsupported format version {} (this build reads version {})", version,
                     kArchiveVersion));
  }
  const auto count = load<std::uint32_t>(bytes_, 12);
  const auto payload = load<std::uint64_t>(bytes_, 16);
  if (payload > size) {
    fail(fmt::format("truncated: the header announces {} bytes of entries, the file has {} bytes",
                     payload, size));
  }
  const std::size_t expected = kHeaderSize + payload + kChecksumSize;
  if (size < expected)
    fail(fmt::format("truncated: expected {} bytes, the file has {}", expected, size));
  if (size > expected) {
    fail(fmt::format("{} unexpected bytes after the end of the archive ({} expected)",
                     size - expected, expected));
  }
  const auto stored = load<std::uint64_t>(bytes_, expected - kChecksumSize);
  if (stored != hash::fnv1a(std::string_view(bytes_).substr(0, expected - kChecksumSize))) {
    fail("checksum mismatch: the file is corrupt");
  }
  // The checksum held, so a bad entry table means a writer bug; check bounds all the same.
  std::size_t at = kHeaderSize;
  const std::size_t end = kHeaderSize + payload;
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto need = [&](std::size_t n) {
      if (end - at < n) fail(fmt::format("corrupt entry table at entry {}", i));
    };
    need(4);
    const auto name_size = load<std::uint32_t>(bytes_, at);
    at += 4;
    need(name_size + 9);
    std::string name = bytes_.substr(at, name_size);
    at += name_size;
    const auto kind = load<std::uint8_t>(bytes_, at);
    const auto rows = load<std::uint32_t>(bytes_, at + 1);
    const auto cols = load<std::uint32_t>(bytes_, at + 5);
    at += 9;
    if (kind < kFloat32 || kind > kInt64)
      fail(fmt::format("entry '{}' has unknown type {}", name, kind));
    constexpr auto kMaxSide = static_cast<std::uint32_t>(std::numeric_limits<int>::max());
    const std::uint64_t values = static_cast<std::uint64_t>(rows) * cols;  // < 2^64
    if (rows > kMaxSide || cols > kMaxSide || values > (end - at) / element_size(kind)) {
      fail(fmt::format("corrupt entry table: entry '{}' of {}x{} does not fit", name, rows, cols));
    }
    Entry entry{kind, static_cast<int>(rows), static_cast<int>(cols), 0};
    entry.offset = at;
    at += element_size(kind) * values;
    if (!entries_.emplace(name, entry).second) fail(fmt::format("duplicate entry '{}'", name));
  }
  if (at != end) fail(fmt::format("{} bytes after the last entry", end - at));
}

bool ArchiveReader::contains(std::string_view name) const {
  return entries_.find(name) != entries_.end();
}

std::vector<std::string> ArchiveReader::names() const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_) out.push_back(name);
  return out;
}

std::optional<std::string> ArchiveReader::first_non_finite() const {
  const auto finite = [this](const Entry& e, auto zero) {
    const std::size_t count = static_cast<std::size_t>(e.rows) * static_cast<std::size_t>(e.cols);
    for (std::size_t i = 0; i < count; ++i) {
      if (!std::isfinite(load<decltype(zero)>(bytes_, e.offset + i * sizeof zero))) return false;
    }
    return true;
  };
  for (const auto& [name, e] : entries_) {
    if ((e.kind == kFloat32 && !finite(e, 0.0f)) || (e.kind == kFloat64 && !finite(e, 0.0))) {
      return name;
    }
  }
  return std::nullopt;
}

const ArchiveReader::Entry& ArchiveReader::find(std::string_view name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) fail(fmt::format("missing entry '{}'", name));
  return it->second;
}

template <typename T>
std::pair<Eigen::Index, Eigen::Index> ArchiveReader::matrix_shape(std::string_view name) const {
  const Entry& e = find(name);
  if (e.kind != kind_of<T>()) {
    fail(fmt::format("entry '{}' is {}, expected {}", name, kind_name(e.kind),
                     kind_name(kind_of<T>())));
  }
  return {e.rows, e.cols};
}

template <typename T>
void ArchiveReader::check_matrix(std::string_view name, Eigen::Index rows,
                                 Eigen::Index cols) const {
  const Entry& e = find(name);
  matrix_shape<T>(name);
  if (e.rows != rows || e.cols != cols) {
    fail(fmt::format("entry '{}' is {} in the file, the model has {}", name, shape(e.rows, e.cols),
                     shape(static_cast<int>(rows), static_cast<int>(cols))));
  }
}

template <typename T>
void ArchiveReader::read_matrix(std::string_view name, MatrixRef<T> out) const {
  check_matrix<T>(name, out.rows(), out.cols());
  // Row by row: a block's rows need not be contiguous. An empty row may have no buffer at all,
  // and memcpy from or to null is undefined.
  const char* from = bytes_.data() + find(name).offset;
  const std::size_t row_bytes = sizeof(T) * static_cast<std::size_t>(out.cols());
  if (row_bytes == 0) return;
  for (Eigen::Index i = 0; i < out.rows(); ++i, from += row_bytes) {
    std::memcpy(out.row(i).data(), from, row_bytes);
  }
}

std::int64_t ArchiveReader::read_int(std::string_view name) const {
  const Entry& e = find(name);
  if (e.kind != kInt64)
    fail(fmt::format("entry '{}' is {}, expected int64", name, kind_name(e.kind)));
  return load<std::int64_t>(bytes_, e.offset);
}

template <typename T>
void ArchiveReader::load_parameters(std::string_view group,
                                    const ParameterList<T>& parameters) const {
  std::vector<std::string> expected;
  for (const BasicParameter<T>* p : parameters) {
    expected.push_back(fmt::format("{}/{}", group, p->name));
    check_matrix<T>(expected.back(), p->value.rows(), p->value.cols());
  }
  const std::string prefix = fmt::format("{}/", group);
  for (const auto& [name, entry] : entries_) {
    const bool in_group = name.compare(0, prefix.size(), prefix) == 0;
    if (in_group && std::find(expected.begin(), expected.end(), name) == expected.end()) {
      fail(fmt::format("entry '{}' matches no parameter of the model", name));
    }
  }
  for (std::size_t i = 0; i < parameters.size(); ++i)
    read_matrix<T>(expected[i], parameters[i]->value);
}

#define MTHRL_NN_INSTANTIATE(T)                                                                   \
  template void ArchiveWriter::add_matrix<T>(std::string, ConstMatrixRef<T>);                     \
  template void ArchiveWriter::add_parameters<T>(std::string_view, const ParameterList<T>&);      \
  template void ArchiveReader::read_matrix<T>(std::string_view, MatrixRef<T>) const;              \
  template std::pair<Eigen::Index, Eigen::Index> ArchiveReader::matrix_shape<T>(std::string_view) \
      const;                                                                                      \
  template void ArchiveReader::check_matrix<T>(std::string_view, Eigen::Index, Eigen::Index)      \
      const;                                                                                      \
  template void ArchiveReader::load_parameters<T>(std::string_view, const ParameterList<T>&) const;
MTHRL_NN_INSTANTIATE(float)
MTHRL_NN_INSTANTIATE(double)
#undef MTHRL_NN_INSTANTIATE

}  // namespace mthrl::nn
