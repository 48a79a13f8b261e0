#include "progress_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"

namespace mthrl::runner {

ProgressLog::ProgressLog(std::filesystem::path path, std::string fixed_header)
    : path_(std::move(path)), fixed_header_(std::move(fixed_header)) {
  rewrite();
}

std::string ProgressLog::header() const {
  std::string text = fixed_header_;
  for (const std::string& name : extra_names_) text += "," + name;
  return text + "\n";
}

std::string ProgressLog::format_row(const Row& row) const {
  std::string text = row.fixed;
  for (std::size_t i = 0; i < extra_names_.size(); ++i) {
    text += ",";
    if (i < row.extra.size()) text += row.extra[i];
  }
  return text + "\n";
}

void ProgressLog::rewrite() {
  out_.close();
  std::string text = header();
  for (const Row& row : rows_) text += format_row(row);
  write_file_atomically(path_, text);
  out_.open(path_, std::ios::app | std::ios::binary);
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot append", path_.string()));
}

void ProgressLog::add(std::string fixed_values,
                      const std::vector<std::pair<std::string, double>>& extras) {
  Row row{std::move(fixed_values), std::vector<std::string>(extra_names_.size())};
  bool widened = false;
  for (const auto& [name, value] : extras) {
    auto it = std::find(extra_names_.begin(), extra_names_.end(), name);
    if (it == extra_names_.end()) {
      extra_names_.push_back(name);
      row.extra.emplace_back();
      it = extra_names_.end() - 1;
      widened = true;
    }
    row.extra[static_cast<std::size_t>(it - extra_names_.begin())] = fmt::format("{}", value);
  }
  rows_.push_back(std::move(row));
  if (widened) {
    rewrite();
    return;
  }
  out_ << format_row(rows_.back());
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot append", path_.string()));
}

}  // namespace mthrl::runner
