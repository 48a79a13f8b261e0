#include "mthrl/metrics/result_table.hpp"

#include <stdexcept>
#include <utility>

#include "mthrl/io/atomic_file.hpp"
#include "text_format.hpp"

namespace mthrl::metrics {
namespace {

// One column of Table II: what it shows and how.
struct Column {
  Metric metric;
  const char* markdown;
  const char* latex;
  int decimals;
  bool percent;  // the mean in percent, without a std
};

constexpr Column kColumns[] = {
    {Metric::kTR, "TR", "\\textbf{TR}", 2, false},
    {Metric::kDS, "DS [m/s]", "\\textbf{DS} {[}$m/s${]}", 2, false},
    {Metric::kTLC, "TLC", "\\textbf{TLC}", 2, false},
    {Metric::kAS, "AS [rad]", "\\textbf{AS} {[}$rad${]}", 3, false},
    {Metric::kAA, "AA [m/s^2]", "\\textbf{AA} {[}$m/s^2${]}", 2, false},
    {Metric::kCDD, "CDD [m]", "\\textbf{CDD} {[}$m${]}", 2, false},
    {Metric::kCRStep, "CR_step", "\\textbf{CR}$_\\mathrm{step}$", 2, true},
    {Metric::kCREpisode, "CR_episode", "\\textbf{CR}$_\\mathrm{episode}$", 2, true},
    {Metric::kTTCT, "TTC-T [s]", "\\textbf{TTC-T} {[}$s${]}", 2, false},
    {Metric::kTTCC, "TTC-C [s]", "\\textbf{TTC-C} {[}$s${]}", 2, false},
};

std::string cell(const ResultRow& row, const Column& c) {
  const MeanStd& v = row.stats[c.metric];
  if (c.percent) return detail::fixed(100 * v.mean, c.decimals) + "%";
  return detail::fixed(v.mean, c.decimals) + "(" + detail::fixed(v.std, c.decimals) + ")";
}

std::string markdown_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string latex_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void ResultTable::add(std::string method, const SummaryStats& stats) {
  if (method.empty()) throw std::invalid_argument("metrics: a table row needs a method name");
  rows_.push_back({.method = std::move(method), .stats = stats});
}

void ResultTable::add(std::string method, std::span<const EpisodeSummary> episodes) {
  add(std::move(method), summarize(episodes));
}

std::string ResultTable::markdown() const {
  std::string text = "| Method |";
  std::string rule = "|:---|";
  for (const Column& c : kColumns) {
    text += std::string(" ") + c.markdown + " |";
    rule += "---:|";
  }
  text += '\n' + rule + '\n';
  for (const ResultRow& row : rows_) {
    text += "| " + markdown_escape(row.method) + " |";
    for (const Column& c : kColumns) text += " " + cell(row, c) + " |";
    text += '\n';
  }
  return text;
}

std::string ResultTable::csv() const {
  std::string text = "method";
  for (const Column& c : kColumns) text += std::string(",") + std::string(csv_name(c.metric));
  text += '\n';
  for (const ResultRow& row : rows_) {
    text += detail::csv_field(row.method);
    for (const Column& c : kColumns) text += "," + cell(row, c);
    text += '\n';
  }
  return text;
}

std::string ResultTable::latex() const {
  // The paper's grouped header: Overall Perf. (TR), Efficiency (DS, TLC), Action Consistency
  // (AS, AA, CDD) and Safety (the two CRs and the two TTCs).
  std::string text =
      "% Laid out like Table II of the paper; needs \\usepackage{booktabs,multirow}.\n"
      "\\begin{tabular}{ccccccccccc}\n"
      "\\toprule\n"
      "\\multirow{2}{*}{\\textbf{Method}} & \\textbf{Overall Perf.} & "
      "\\multicolumn{2}{c}{\\textbf{Efficiency}} & "
      "\\multicolumn{3}{c}{\\textbf{Action Consistency}} & "
      "\\multicolumn{4}{c}{\\textbf{Safety}} \\\\\n"
      "\\cmidrule(lr){2-2} \\cmidrule(lr){3-4} \\cmidrule(lr){5-7} \\cmidrule(lr){8-11}\n";
  for (const Column& c : kColumns) text += std::string(" & ") + c.latex;
  text += " \\\\\n\\midrule\n";
  for (const ResultRow& row : rows_) {
    text += latex_escape(row.method);
    for (const Column& c : kColumns) {
      std::string value = cell(row, c);
      if (c.percent) value.insert(value.size() - 1, "\\");
      text += " & " + value;
    }
    text += " \\\\\n";
  }
  text += "\\bottomrule\n\\end{tabular}\n";
  return text;
}

void ResultTable::write(const std::filesystem::path& dir) const {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw std::runtime_error(dir.string() + ": cannot create directory (" + error.message() + ")");
  }
  write_file_atomically(dir / "table.md", markdown());
  write_file_atomically(dir / "table.csv", csv());
  write_file_atomically(dir / "table.tex", latex());
}

}  // namespace mthrl::metrics
