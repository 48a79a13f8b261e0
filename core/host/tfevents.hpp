#pragma once
// TensorBoard event files (scalars only), written without TensorFlow: a TFRecord file of Event
// protocol buffers, encoded by hand.
//
//   TFRecord record:  u64 length (LE) | u32 masked CRC-32C of the length | data | u32 masked
//                     CRC-32C of the data;  masked(c) = ((c >> 15) | (c << 17)) + 0xa282ead8
//   Event:            1 wall_time (double) | 2 step (int64) | 3 file_version (string) |
//                     5 summary { 1 value { 1 tag (string) | 2 simple_value (float) } }
//
// The first record is the file_version event "brain.Event:2", as TensorBoard expects.

#include <cstdint>
#include <string>
#include <string_view>

namespace mthrl::host::tensorboard {

// CRC-32C (Castagnoli), as TFRecord frames use it.
std::uint32_t crc32c(std::string_view bytes);

class EventFile {
 public:
  explicit EventFile(double wall_time);  // starts with the file_version event
  void scalar(std::string_view tag, std::int64_t step, double wall_time, float value);
  const std::string& bytes() const { return bytes_; }

 private:
  void record(const std::string& event);
  std::string bytes_;
};

}  // namespace mthrl::host::tensorboard
