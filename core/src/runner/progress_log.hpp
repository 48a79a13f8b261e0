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
  // `fixed_header` names the columns every row has ("episode,seed,..."); rows add named extra
  // values after them.
  ProgressLog(std::filesystem::path path, std::string fixed_header);

  // One row: the fixed columns' values, comma-separated, and named extras (a column each, in
  // the order first seen).
  void add(std::string fixed_values, const std::vector<std::pair<std::string, double>>& extras);

 private:
  struct Row {
    std::string fixed;
    std::vector<std::string> extra;  // by extra column, "" where the row has no value
  };
  std::string header() const;
  std::string format_row(const Row& row) const;
  void rewrite();

  std::filesystem::path path_;
  std::string fixed_header_;
  std::vector<std::string> extra_names_;
  std::vector<Row> rows_;
  std::ofstream out_;
};

}  // namespace mthrl::runner
