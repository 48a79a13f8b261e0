#pragma once
// A small reader for the comma-separated files of the parity workflow (highway-env's *_init.csv
// and trajectories): a header line, then rows of plain fields (no quoting). Errors name the file,
// the 1-based line and the column.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace highway {

class CsvTable {
 public:
  // Reads `path`; throws std::runtime_error when it cannot be read (a directory), is larger than
  // kMaxBytes, is empty, or a row has a different number of fields than the header.
  static constexpr std::uintmax_t kMaxBytes = std::uintmax_t{64} << 20;
  static CsvTable read(const std::string& path);
  // Parses `text`; `origin` names it in error messages.
  static CsvTable parse(const std::string& text, const std::string& origin);

  std::size_t rows() const { return rows_.size(); }
  // Index of a header column; throws naming the file when it is missing.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  const std::string& field(std::size_t row, std::size_t column) const { return rows_[row][column]; }

  // 1-based line of a row in the file, for messages.
  std::size_t line(std::size_t row) const { return lines_[row]; }
  // Throws std::runtime_error "file:line: column 'name': what".
  [[noreturn]] void fail(std::size_t row, std::size_t column, const std::string& what) const;

  // Typed access; a field that does not parse throws "file:line: column 'x': ...".
  double number(std::size_t row, std::size_t column) const;
  long long integer(std::size_t row, std::size_t column) const;
  bool empty(std::size_t row, std::size_t column) const { return field(row, column).empty(); }
  const std::vector<std::string>& header() const { return header_; }

 private:
  std::string origin_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::size_t> lines_;  // 1-based line number of each row
};

}  // namespace highway
