#include "progress_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/read_file.hpp"

namespace mthrl::runner {

ProgressLog::ProgressLog(std::filesystem::path path, std::string fixed_header,
                         std::int64_t keep_rows)
    : path_(std::move(path)), fixed_header_(std::move(fixed_header)) {
  if (keep_rows > 0) keep(keep_rows);
  rewrite();
}

void ProgressLog::keep(std::int64_t rows) {
  const auto fail = [&](const std::string& reason) {
    throw std::runtime_error(fmt::format("{}: {}", path_.string(), reason));
  };
  std::istringstream in(io::read_file_bounded(path_, kMaxBytes));
  std::string line;
  if (!std::getline(in, line) ||
      !(line == fixed_header_ || line.starts_with(fixed_header_ + ","))) {
    fail("not the log of this run (its header differs)");
  }
  for (std::size_t at = fixed_header_.size(); at < line.size();) {
    const std::size_t end = std::min(line.find(',', at + 1), line.size());
    extra_names_.push_back(line.substr(at + 1, end - at - 1));
    at = end;
  }
  const auto fixed_columns = std::count(fixed_header_.begin(), fixed_header_.end(), ',') + 1;
  while (static_cast<std::int64_t>(rows_.size()) < rows && std::getline(in, line)) {
    // The fixed part ends at the fixed_columns-th comma; the extras follow, one per column.
    std::size_t at = 0;
    for (auto c = 0; c < fixed_columns && at != std::string::npos; ++c) at = line.find(',', at + 1);
    Row row{line.substr(0, at), {}};
    while (at != std::string::npos && at < line.size()) {
      const std::size_t end = line.find(',', at + 1);
      row.extra.push_back(line.substr(at + 1, end == std::string::npos ? end : end - at - 1));
      at = end;
    }
    if (in.eof() || row.extra.size() > extra_names_.size()) fail("a row is cut or too wide");
    rows_.push_back(std::move(row));
  }
  if (static_cast<std::int64_t>(rows_.size()) < rows) {
    fail(fmt::format("holds {} rows, the checkpoint covers {}", rows_.size(), rows));
  }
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
