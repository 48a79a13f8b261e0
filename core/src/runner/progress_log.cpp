#include "progress_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"

namespace mthrl::runner {

ProgressLog::ProgressLog(std::filesystem::path path, std::vector<std::string> fixed)
    : path_(std::move(path)), fixed_(std::move(fixed)) {
  rewrite();
}

std::string ProgressLog::header() const {
  std::vector<std::string> names = fixed_;
  names.insert(names.end(), extra_names_.begin(), extra_names_.end());
  return fmt::format("{}\n", fmt::join(names, ","));
}

std::string ProgressLog::format_row(std::size_t row) const {
  std::vector<std::string> cells = rows_[row];
  cells.resize(fixed_.size() + extra_names_.size());
  return fmt::format("{}\n", fmt::join(cells, ","));
}

void ProgressLog::rewrite() {
  out_.close();
  std::string text = header();
  for (std::size_t r = 0; r < rows_.size(); ++r) text += format_row(r);
  write_file_atomically(path_, text);
  out_.open(path_, std::ios::app | std::ios::binary);
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot append", path_.string()));
}

void ProgressLog::add(const std::vector<std::string>& fixed_values,
                      const std::vector<std::pair<std::string, double>>& extras) {
  std::vector<std::string> row = fixed_values;
  row.resize(fixed_.size() + extra_names_.size());
  bool widened = false;
  for (const auto& [name, value] : extras) {
    auto it = std::find(extra_names_.begin(), extra_names_.end(), name);
    if (it == extra_names_.end()) {
      extra_names_.push_back(name);
      row.emplace_back();
      it = extra_names_.end() - 1;
      widened = true;
    }
    row[fixed_.size() + static_cast<std::size_t>(it - extra_names_.begin())] =
        fmt::format("{}", value);
  }
  rows_.push_back(std::move(row));
  if (widened) {
    rewrite();
    return;
  }
  out_ << format_row(rows_.size() - 1);
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot append", path_.string()));
}

}  // namespace mthrl::runner
