#pragma once
// ProgressLog: a CSV whose columns can grow. progress.csv gains the learners' loss columns only
// once they first train (after their warm-up), so a row with a new column rewrites the file
// under the wider header, atomically, and every other row is appended. A resumed run reopens the
// log cut back to the rows its checkpoint covers (a crash may have appended more, or torn the
// last one).

#include <cstdint>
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
  // With `keep_rows` 0 the file starts anew; otherwise the existing file's header and first
  // `keep_rows` rows are kept and the rest is dropped. Throws std::runtime_error naming the file
  // when it is not such a log, holds fewer rows, or is larger than kMaxBytes.
  ProgressLog(std::filesystem::path path, std::string fixed_header, std::int64_t keep_rows = 0);

  static constexpr std::size_t kMaxBytes = std::size_t{1} << 30;

  // One row: the fixed columns' values, comma-separated, and named extras (a column each, in
  // the order first seen).
  void add(std::string fixed_values, const std::vector<std::pair<std::string, double>>& extras);
  // Rewrites the file atomically (fsync included), so that its rows so far survive a power cut:
  // before a checkpoint that covers them.
  void sync() { rewrite(); }

 private:
  struct Row {
    std::string fixed;
    std::vector<std::string> extra;  // by extra column, "" where the row has no value
  };
  std::string header() const;
  std::string format_row(const Row& row) const;
  void rewrite();
  void keep(std::int64_t rows);

  std::filesystem::path path_;
  std::string fixed_header_;
  std::vector<std::string> extra_names_;
  std::vector<Row> rows_;
  std::ofstream out_;
};

}  // namespace mthrl::runner
