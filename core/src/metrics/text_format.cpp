#include "text_format.hpp"

#include <fmt/format.h>

namespace mthrl::metrics::detail {

std::string fixed(double v, int precision) {
  std::string text = fmt::format("{:.{}f}", v, precision);
  if (text.starts_with('-') && text.find_first_not_of("-0.") == std::string::npos) {
    text.erase(0, 1);
  }
  return text;
}

std::string exact(double v) { return fmt::format("{}", v); }

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

}  // namespace mthrl::metrics::detail
