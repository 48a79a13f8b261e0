#include "csv_table.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mthrl/io/read_file.hpp"

namespace highway {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  return parse(mthrl::io::read_file_bounded(path, kMaxBytes), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& origin) {
  CsvTable table;
  table.origin_ = origin;
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields = split(line);
    if (table.header_.empty()) {
      table.header_ = std::move(fields);
      continue;
    }
    if (fields.size() != table.header_.size()) {
      throw std::runtime_error(fmt::format("{}:{}: expected {} fields (as in the header), got {}",
                                           origin, line_number, table.header_.size(),
                                           fields.size()));
    }
    table.rows_.push_back(std::move(fields));
    table.lines_.push_back(line_number);
  }
  if (table.header_.empty()) throw std::runtime_error(fmt::format("{}: empty file", origin));
  return table;
}

bool CsvTable::has_column(const std::string& name) const {
  for (const std::string& h : header_) {
    if (h == name) return true;
  }
  return false;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  throw std::runtime_error(fmt::format("{}: missing column '{}'", origin_, name));
}

void CsvTable::fail(std::size_t row, std::size_t column, const std::string& what) const {
  throw std::runtime_error(
      fmt::format("{}:{}: column '{}': {}", origin_, lines_[row], header_[column], what));
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& text = field(row, column);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    fail(row, column, fmt::format("expected a number, got '{}'", text));
  }
  return value;
}

long long CsvTable::integer(std::size_t row, std::size_t column) const {
  const std::string& text = field(row, column);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    fail(row, column, fmt::format("expected an integer, got '{}'", text));
  }
  return value;
}

}  // namespace highway
