#include "tfevents.hpp"

#include <array>
#include <cstring>

namespace mthrl::host::tensorboard {

namespace {

constexpr std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0x82F63B78u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

std::uint32_t masked(std::uint32_t crc) { return ((crc >> 15) | (crc << 17)) + 0xa282ead8u; }

void little_endian(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}

void varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7F) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}

// A length-delimited field (wire type 2).
void bytes_field(std::string& out, int field, std::string_view data) {
  varint(out, (static_cast<std::uint64_t>(field) << 3) | 2);
  varint(out, data.size());
  out += data;
}

void double_field(std::string& out, int field, double v) {
  varint(out, (static_cast<std::uint64_t>(field) << 3) | 1);
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  little_endian(out, bits, 8);
}

}  // namespace

std::uint32_t crc32c(std::string_view bytes) {
  static constexpr std::array<std::uint32_t, 256> table = crc_table();
  std::uint32_t c = 0xFFFFFFFFu;
  for (char b : bytes) c = table[(c ^ static_cast<unsigned char>(b)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

EventFile::EventFile(double wall_time) {
  std::string event;
  double_field(event, 1, wall_time);
  bytes_field(event, 3, "brain.Event:2");
  record(event);
}

void EventFile::scalar(std::string_view tag, std::int64_t step, double wall_time, float value) {
  std::string v;
  bytes_field(v, 1, tag);
  varint(v, (2 << 3) | 5);  // simple_value: a 32-bit float
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  little_endian(v, bits, 4);
  std::string summary;
  bytes_field(summary, 1, v);
  std::string event;
  double_field(event, 1, wall_time);
  varint(event, 2 << 3);  // step
  varint(event, static_cast<std::uint64_t>(step));
  bytes_field(event, 5, summary);
  record(event);
}

void EventFile::record(const std::string& event) {
  std::string length;
  little_endian(length, event.size(), 8);
  bytes_ += length;
  little_endian(bytes_, masked(crc32c(length)), 4);
  bytes_ += event;
  little_endian(bytes_, masked(crc32c(event)), 4);
}

}  // namespace mthrl::host::tensorboard
