#include "mthrl/io/csv_columns.hpp"

#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "mthrl/io/read_file.hpp"

namespace mthrl::io {

namespace {

// The fields of one line, as views into it.
std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

std::vector<std::string> CsvColumns::names() const {
  std::vector<std::string> out;
  for (const auto& [name, values] : columns_) out.push_back(name);
  return out;
}

const std::vector<double>& CsvColumns::at(std::string_view name) const {
  for (const auto& [n, values] : columns_) {
    if (n == name) return values;
  }
  throw std::out_of_range(fmt::format("csv: no column '{}' was read", name));
}

CsvColumns parse_csv_columns(std::string_view text, std::string_view origin,
                             std::vector<std::string> names, EmptyField empty) {
  CsvColumns out;
  std::vector<std::size_t> index;  // of each picked name in the header
  std::size_t header_fields = 0;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    start = end + 1;
    ++line_number;
    const std::vector<std::string_view> fields = split(line);
    if (line_number == 1) {
      header_fields = fields.size();
      if (names.empty()) names.assign(fields.begin(), fields.end());
      for (const std::string& name : names) {
        std::size_t k = 0;
        while (k < fields.size() && fields[k] != name) ++k;
        if (k == fields.size()) {
          throw std::runtime_error(fmt::format("{}:1: no column '{}'", origin, name));
        }
        index.push_back(k);
        out.columns_.emplace_back(name, std::vector<double>{});
      }
      continue;
    }
    if (line.empty()) continue;
    if (fields.size() != header_fields) {
      throw std::runtime_error(fmt::format("{}:{}: {} fields, the header has {}", origin,
                                           line_number, fields.size(), header_fields));
    }
    for (std::size_t c = 0; c < index.size(); ++c) {
      const std::string_view field = fields[index[c]];
      if (field.empty() && empty == EmptyField::kNaN) {
        out.columns_[c].second.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      double value = 0;
      const auto [stop, error] = std::from_chars(field.data(), field.data() + field.size(), value);
      if (error != std::errc() || stop != field.data() + field.size() || field.empty()) {
        throw std::runtime_error(fmt::format("{}:{}: column '{}': '{}' is not a number", origin,
                                             line_number, names[c], field));
      }
      out.columns_[c].second.push_back(value);
    }
  }
  if (line_number == 0) throw std::runtime_error(fmt::format("{}: empty, no header", origin));
  return out;
}

CsvColumns read_csv_columns(const std::filesystem::path& path, std::vector<std::string> names,
                            EmptyField empty, std::size_t max_bytes) {
  return parse_csv_columns(read_file_bounded(path, max_bytes), path.string(), std::move(names),
                           empty);
}

}  // namespace mthrl::io
