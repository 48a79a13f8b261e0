#pragma once
// A cursor over the lines and comma-separated cells of a CSV file held in memory, which knows
// where it is (file, row, column) so that every problem is reported there. Private to the highD
// reader.

#include <string>
#include <string_view>
#include <vector>

#include "mthrl/highd/recording.hpp"

namespace mthrl::highd::detail {

class CsvCursor {
 public:
  CsvCursor(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  // Moves to the next line; false at the end of the text (a final newline ends no row).
  bool next_line();
  int row() const { return row_; }
  int column() const { return column_; }
  const std::string& file() const { return file_; }
  // The next cell of the current line; an error naming `name` when the line has no more cells.
  std::string_view next_cell(const char* name);
  // An error when the current line has cells left.
  void end_of_row();
  // Throws RecordingError at this file and row, and at `column` (0: the whole row).
  [[noreturn]] void fail(int column, const std::string& problem) const;

  // Reads cells into fields, checking their type.
  void read(const char* name, int& out);
  void read(const char* name, double& out, Notation = Notation::kFixed);
  void read(const char* name, std::string& out);
  void read(const char* name, VehicleClass& out);
  void read(const char* name, std::vector<double>& out);  // lane markings: "a;b;c"

  // Checks that the current line is the header listing `names`, in order.
  void expect_header(const std::vector<std::string>& names);

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  std::string_view line_, rest_;
  bool cells_left_ = false;
  int row_ = 0, column_ = 0;
};

// The column names of a row type, in file order (from its visit()).
template <class T>
std::vector<std::string> column_names() {
  std::vector<std::string> names;
  T probe{};
  T::visit(probe,
           [&](const char* name, auto&, Notation = Notation::kFixed) { names.emplace_back(name); });
  return names;
}

}  // namespace mthrl::highd::detail
