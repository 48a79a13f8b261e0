#include "mthrl/rl/state_io.hpp"

#include <bit>
#include <istream>
#include <ostream>
#include <string_view>

namespace mthrl::rl {

namespace {

constexpr std::string_view kMagic = "MTHRL-ST";

std::string rng_word(std::string_view name, int i) {
  return std::string(name) + "/" + std::to_string(i);
}

}  // namespace

void StateWriter::add_int(std::string name, std::int64_t value) {
  archive_.add_int(std::move(name), value);
}

void StateWriter::add_uint(std::string name, std::uint64_t value) {
  archive_.add_int(std::move(name), std::bit_cast<std::int64_t>(value));
}

void StateWriter::add_real(std::string name, double value) {
  nn::MatrixR<double> m(1, 1);
  m(0, 0) = value;
  archive_.add_matrix<double>(std::move(name), m);
}

void StateWriter::add_rng(std::string name, const Rng& rng) {
  for (int i = 0; i < 4; ++i) add_uint(rng_word(name, i), rng.state()[i]);
}

void StateWriter::write(std::ostream& out) const {
  const std::string bytes = archive_.bytes();
  std::uint64_t size = bytes.size();
  unsigned char size_le[8];
  for (int i = 0; i < 8; ++i) size_le[i] = static_cast<unsigned char>(size >> (8 * i));
  out.write(kMagic.data(), kMagic.size());
  out.write(reinterpret_cast<const char*>(size_le), 8);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

StateReader StateReader::read(std::istream& in, std::string source) {
  char magic[8];
  unsigned char size_le[8];
  if (!in.read(magic, 8) || std::string_view(magic, 8) != kMagic) {
    throw nn::ArchiveError(source, "not a policy state stream (no MTHRL-ST header)");
  }
  if (!in.read(reinterpret_cast<char*>(size_le), 8)) {
    throw nn::ArchiveError(source, "truncated state header");
  }
  std::uint64_t size = 0;
  for (int i = 0; i < 8; ++i) size |= static_cast<std::uint64_t>(size_le[i]) << (8 * i);
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) {
    throw nn::ArchiveError(source, "truncated state: expected " + std::to_string(size) +
                                       " bytes, got " + std::to_string(in.gcount()));
  }
  return StateReader(nn::ArchiveReader::parse(std::move(bytes), std::move(source)));
}

std::int64_t StateReader::read_int(std::string_view name) const { return archive_.read_int(name); }

std::uint64_t StateReader::read_uint(std::string_view name) const {
  return std::bit_cast<std::uint64_t>(archive_.read_int(name));
}

double StateReader::read_real(std::string_view name) const {
  nn::MatrixR<double> m(1, 1);
  archive_.read_matrix<double>(name, m);
  return m(0, 0);
}

void StateReader::read_rng(std::string_view name, Rng& rng) const {
  Rng::State state;
  for (int i = 0; i < 4; ++i) state[i] = read_uint(rng_word(name, i));
  rng.set_state(state);
}

}  // namespace mthrl::rl
