#include "plot_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/csv_columns.hpp"
#include "mthrl/metrics/statistics.hpp"
#include "run_setup.hpp"

namespace mthrl::host::plot {

namespace {

namespace fs = std::filesystem;

bool is_run(const fs::path& dir) { return fs::exists(dir / "run.yaml"); }

}  // namespace

std::vector<MethodRuns> find_runs(const fs::path& dir) {
  if (is_run(dir)) return {{read_recorded_method(dir), {dir}}};
  const fs::path runs = dir / "runs";
  if (!fs::is_directory(runs)) {
    throw std::invalid_argument(fmt::format(
        "{}: neither a run directory (run.yaml) nor a sweep directory (runs/)", dir.string()));
  }
  std::vector<fs::path> dirs;
  for (const fs::directory_entry& e : fs::directory_iterator(runs)) {
    // A run under way (<id>.partial) is not drawn: its curve would cut the others short.
    if (e.is_directory() && is_run(e.path()) && e.path().extension() != ".partial") {
      dirs.push_back(e.path());
    }
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<MethodRuns> out;
  std::map<std::string, std::size_t> index;
  for (const fs::path& run : dirs) {
    const std::string method = read_recorded_method(run);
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
  std::string text = "# episode mean mean-std mean+std (TR, moving average; std over the runs)\n";
  std::vector<double> at_episode(smoothed.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t r = 0; r < smoothed.size(); ++r) at_episode[r] = smoothed[r][i];
    const metrics::MeanStd band = metrics::mean_std(at_episode);
    text += fmt::format("{} {} {} {}\n", episodes[i], band.mean, band.mean - band.std,
                        band.mean + band.std);
  }
  write_file_atomically(out, text);
  return true;
}

bool read_test_distributions(const MethodRuns& m, metrics::StepDistributions& out) {
  out = {};
  for (const fs::path& run : m.runs) {
    const fs::path file = run / "test" / "distributions.csv";
    if (fs::exists(file)) out.merge(metrics::StepDistributions::read_csv(file));
  }
  return out.steps() > 0;
}

void write_joint_histogram(const metrics::StepDistributions& d,
                           metrics::StepDistributions::Joint joint, const fs::path& out) {
  const auto [x, y] = metrics::StepDistributions::axes(joint);
  std::string text = fmt::format("# {} {} percent of the test steps\n", x.column, y.column);
  for (int i = 0; i < x.bins; ++i) {
    for (int j = 0; j < y.bins; ++j) {
      text += fmt::format("{} {} {}\n", x.centre(i), y.centre(j), d.percent(joint, i, j));
    }
    text += '\n';  // gnuplot's scan separator
  }
  write_file_atomically(out, text);
}

void write_ttc_boxes(const metrics::StepDistributions& d, TtcSteps steps, const fs::path& out) {
  using Ttc = metrics::StepDistributions::Ttc;
  std::string text =
      fmt::format("# k whisker_low q1 median q3 whisker_high [s]; k 0: TTC-C, 1: TTC-T; {}\n",
                  steps == TtcSteps::kAll ? "all test steps" : "the test steps below the 10 s cap");
  for (const Ttc which : {Ttc::kCurrent, Ttc::kTarget}) {
    const std::optional<metrics::TtcBox> b =
        steps == TtcSteps::kAll ? d.box(which) : d.box_below_cap(which);
    if (!b) continue;
    text += fmt::format("{} {} {} {} {} {}\n", static_cast<int>(which), b->whisker_low, b->q1,
                        b->median, b->q3, b->whisker_high);
  }
  write_file_atomically(out, text);
}

}  // namespace mthrl::host::plot
