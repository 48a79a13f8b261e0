#pragma once
// ProgressLog: a CSV whose columns can grow. progress.csv gains the learners' loss columns only
// once they first train (after their warm-up), so a row with a new column rewrites the file
// under the wider header, atomically, and every other row is appended.

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace mthrl::runner {

class ProgressLog {
 public:
  // `fixed` are the columns every row has, in order; rows add named extra values after them.
  ProgressLog(std::filesystem::path path, std::vector<std::string> fixed);

  // One row: the fixed columns' formatted values, and named extras (a column each, in the order
  // first seen).
  void add(const std::vector<std::string>& fixed_values,
           const std::vector<std::pair<std::string, double>>& extras);

 private:
  std::string header() const;
  std::string format_row(std::size_t row) const;
  void rewrite();

  std::filesystem::path path_;
  std::vector<std::string> fixed_, extra_names_;
  std::vector<std::vector<std::string>> rows_;  // every column, "" where a row has no value
  std::ofstream out_;
};

}  // namespace mthrl::runner
