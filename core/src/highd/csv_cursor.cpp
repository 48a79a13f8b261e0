#include "csv_cursor.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "mthrl/highd/io.hpp"

namespace mthrl::highd::detail {
namespace {

std::string shown(std::string_view cell) {
  return cell.size() > 40 ? std::string(cell.substr(0, 40)) + "..." : std::string(cell);
}

}  // namespace

bool CsvCursor::next_line() {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  line_ = text_.substr(pos_, end - pos_);
  if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
  pos_ = end + 1;
  rest_ = line_;
  cells_left_ = true;
  ++row_;
  column_ = 0;
  return true;
}

std::string_view CsvCursor::next_cell(const char* name) {
  ++column_;
  if (!cells_left_) fail(column_, fmt::format("missing column {} ({})", column_, name));
  const std::size_t comma = rest_.find(',');
  std::string_view cell = rest_.substr(0, comma);
  if (comma == std::string_view::npos) {
    cells_left_ = false;
  } else {
    rest_.remove_prefix(comma + 1);
  }
  return cell;
}

void CsvCursor::end_of_row() {
  if (cells_left_) {
    fail(column_ + 1, fmt::format("more than {} columns", column_));
  }
}

void CsvCursor::fail(int column, const std::string& problem) const {
  throw RecordingError(file_, row_, column, problem);
}

void CsvCursor::read(const char* name, int& out) {
  const std::string_view cell = next_cell(name);
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), out);
  if (ec != std::errc() || end != cell.data() + cell.size() || cell.empty()) {
    fail(column_, fmt::format("{}: '{}' is not an integer", name, shown(cell)));
  }
}

void CsvCursor::read(const char* name, double& out, Notation) {
  const std::string_view cell = next_cell(name);
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), out);
  if (ec != std::errc() || end != cell.data() + cell.size() || cell.empty() ||
      !std::isfinite(out)) {
    fail(column_, fmt::format("{}: '{}' is not a finite number", name, shown(cell)));
  }
}

void CsvCursor::read(const char* name, std::string& out) { out = next_cell(name); }

void CsvCursor::read(const char* name, VehicleClass& out) {
  const std::string_view cell = next_cell(name);
  if (cell == "Car") {
    out = VehicleClass::kCar;
  } else if (cell == "Truck") {
    out = VehicleClass::kTruck;
  } else {
    fail(column_, fmt::format("{}: '{}' is neither Car nor Truck", name, shown(cell)));
  }
}

void CsvCursor::read(const char* name, std::vector<double>& out) {
  const std::string_view cell = next_cell(name);
  out.clear();
  std::string_view rest = cell;
  while (true) {
    const std::size_t semicolon = rest.find(';');
    const std::string_view item = rest.substr(0, semicolon);
    double y = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), y);
    if (ec != std::errc() || end != item.data() + item.size() || item.empty() ||
        !std::isfinite(y)) {
      fail(column_,
           fmt::format("{}: '{}' is not a list of numbers separated by ';'", name, shown(cell)));
    }
    if (!out.empty() && !(y > out.back())) {
      fail(column_, fmt::format("{}: '{}' is not ascending", name, shown(cell)));
    }
    out.push_back(y);
    if (semicolon == std::string_view::npos) break;
    rest.remove_prefix(semicolon + 1);
  }
  if (out.size() < 2) {
    fail(column_,
         fmt::format("{}: '{}' needs at least two markings (one lane)", name, shown(cell)));
  }
}

void CsvCursor::expect_header(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const std::string_view cell = next_cell(name.c_str());
    if (cell != name) {
      fail(column_, fmt::format("header: expected '{}', got '{}'", name, shown(cell)));
    }
  }
  end_of_row();
}

}  // namespace mthrl::highd::detail
