#include "plot_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/csv_columns.hpp"
#include "run_setup.hpp"

namespace mthrl::host::plot {

namespace {

namespace fs = std::filesystem;

bool is_run(const fs::path& dir) { return fs::exists(dir / "run.yaml"); }

int bin_of(double v, const Axis& a, int bins) {
  const int b = static_cast<int>((v - a.lo) / (a.hi - a.lo) * bins);
  return std::clamp(b, 0, bins - 1);
}

}  // namespace

std::vector<MethodRuns> find_runs(const fs::path& dir) {
  if (is_run(dir)) return {{read_run_method(dir), {dir}}};
  const fs::path runs = dir / "runs";
  if (!fs::is_directory(runs)) {
    throw std::invalid_argument(fmt::format(
        "{}: neither a run directory (run.yaml) nor a sweep directory (runs/)", dir.string()));
  }
  std::vector<fs::path> dirs;
  for (const fs::directory_entry& e : fs::directory_iterator(runs)) {
    if (e.is_directory() && is_run(e.path())) dirs.push_back(e.path());
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<MethodRuns> out;
  std::map<std::string, std::size_t> index;
  for (const fs::path& run : dirs) {
    const std::string method = read_run_method(run);
    auto [it, added] = index.emplace(method, out.size());
    if (added) out.push_back({method, {}});
    out[it->second].runs.push_back(run);
  }
  if (out.empty()) throw std::invalid_argument(fmt::format("{}: no run in runs/", dir.string()));
  return out;
}

bool write_training_curve(const MethodRuns& m, int window, const fs::path& out) {
  std::vector<std::vector<double>> smoothed;  // per run, per episode
  std::vector<double> episodes;
  for (const fs::path& run : m.runs) {
    const fs::path progress = run / "progress.csv";
    if (!fs::exists(progress)) continue;
    const io::CsvColumns c = io::read_csv_columns(progress, {"episode", "TR"});
    if (c.rows() == 0) continue;
    const std::vector<double>& tr = c.at("TR");
    std::vector<double> s(tr.size());
    double sum = 0;
    for (std::size_t i = 0; i < tr.size(); ++i) {
      sum += tr[i];
      if (i >= static_cast<std::size_t>(window)) sum -= tr[i - window];
      s[i] = sum / static_cast<double>(std::min<std::size_t>(i + 1, window));
    }
    if (episodes.size() < c.rows()) episodes = c.at("episode");
    smoothed.push_back(std::move(s));
  }
  if (smoothed.empty()) return false;
  std::size_t n = episodes.size();
  for (const std::vector<double>& s : smoothed) n = std::min(n, s.size());
  std::string text = "# episode mean min max (TR, moving average)\n";
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0, lo = smoothed[0][i], hi = smoothed[0][i];
    for (const std::vector<double>& s : smoothed) {
      sum += s[i];
      lo = std::min(lo, s[i]);
      hi = std::max(hi, s[i]);
    }
    text += fmt::format("{} {} {} {}\n", episodes[i], sum / smoothed.size(), lo, hi);
  }
  write_file_atomically(out, text);
  return true;
}

bool read_test_steps(const MethodRuns& m, TestSteps& out) {
  static const std::vector<std::string> kColumns = {"speed",    "acceleration", "CDD",
                                                    "steering", "TTC_C",        "TTC_T"};
  out.columns.clear();
  for (const std::string& name : kColumns) out.columns[name];
  for (const fs::path& run : m.runs) {
    const fs::path steps = run / "test" / "steps.csv";
    if (!fs::exists(steps)) continue;
    const io::CsvColumns c = io::read_csv_columns(steps, kColumns);
    for (const std::string& name : kColumns) {
      const std::vector<double>& v = c.at(name);
      out.columns[name].insert(out.columns[name].end(), v.begin(), v.end());
    }
  }
  return !out.at("speed").empty();
}

void write_joint_histogram(const TestSteps& steps, Axis x, Axis y, int bins, const fs::path& out) {
  const std::vector<double>& xs = steps.at(x.column);
  const std::vector<double>& ys = steps.at(y.column);
  std::vector<double> counts(static_cast<std::size_t>(bins * bins), 0.0);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    counts[static_cast<std::size_t>(bin_of(xs[i], x, bins) * bins + bin_of(ys[i], y, bins))] += 1;
  }
  const double total = static_cast<double>(xs.size());
  std::string text = fmt::format("# {} {} percent of the test steps\n", x.column, y.column);
  for (int i = 0; i < bins; ++i) {
    for (int j = 0; j < bins; ++j) {
      text += fmt::format("{} {} {}\n", x.lo + (i + 0.5) * (x.hi - x.lo) / bins,
                          y.lo + (j + 0.5) * (y.hi - y.lo) / bins,
                          100 * counts[static_cast<std::size_t>(i * bins + j)] / total);
    }
    text += '\n';  // gnuplot's scan separator
  }
  write_file_atomically(out, text);
}

void write_ttc(const TestSteps& steps, const fs::path& out) {
  const std::vector<double>& current = steps.at("TTC_C");
  const std::vector<double>& target = steps.at("TTC_T");
  std::string text = "# TTC_C TTC_T [s] per test step\n";
  for (std::size_t i = 0; i < current.size(); ++i) {
    text += fmt::format("{} {}\n", current[i], target[i]);
  }
  write_file_atomically(out, text);
}

}  // namespace mthrl::host::plot
