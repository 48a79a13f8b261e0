#pragma once
// Numeric columns of a CSV file with a header line (progress.csv, steps.csv, ...), picked by
// name: what plots and scripts read back from a run. Every problem is one line naming the file,
// the line and the column; a file over the size limit is refused before it is read.
//
//   const io::CsvColumns c = io::read_csv_columns(run / "progress.csv", {"episode", "TR"});
//   for (std::size_t i = 0; i < c.rows(); ++i) plot(c.at("episode")[i], c.at("TR")[i]);
//
// Fields are plain (no quoting), separated by commas; an empty field of a picked column is an
// error, or NaN when asked for (progress.csv leaves a learner's columns empty until it trains);
// other columns are not read.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mthrl/export.hpp"

namespace mthrl::io {

enum class EmptyField { kError, kNaN };

class MTHRL_API CsvColumns {
 public:
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().second.size(); }
  // The picked names, in the order asked (every column of the header when none was named).
  std::vector<std::string> names() const;
  // A picked column; std::out_of_range for a name that was not picked.
  const std::vector<double>& at(std::string_view name) const;

 private:
  friend MTHRL_API CsvColumns parse_csv_columns(std::string_view, std::string_view,
                                                std::vector<std::string>, EmptyField);
  std::vector<std::pair<std::string, std::vector<double>>> columns_;
};

// The columns `names` of `text` (every column when `names` is empty); `origin` names it in
// errors. Throws std::runtime_error "<origin>:<line>: ..." for a missing column, a short row or
// a field that is not a number.
MTHRL_API CsvColumns parse_csv_columns(std::string_view text, std::string_view origin,
                                       std::vector<std::string> names,
                                       EmptyField empty = EmptyField::kError);
// The same from a file of at most max_bytes.
MTHRL_API CsvColumns read_csv_columns(const std::filesystem::path& path,
                                      std::vector<std::string> names,
                                      EmptyField empty = EmptyField::kError,
                                      std::size_t max_bytes = std::size_t{1} << 30);

}  // namespace mthrl::io
