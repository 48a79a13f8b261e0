#pragma once
// Text helpers shared by the metrics writers.

#include <string>
#include <string_view>

namespace mthrl::metrics::detail {

// v with `precision` decimals; a value that rounds to zero prints without a minus sign.
std::string fixed(double v, int precision);
// The shortest text that reads back as v (fmt's "{}"), for the CSV logs.
std::string exact(double v);
// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view text);

}  // namespace mthrl::metrics::detail
