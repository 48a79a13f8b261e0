// `mthrl plot RUN_DIR|SWEEP_DIR [--out DIR] [--window N]`: the paper's Figs. 3-6 as PNG and SVG
// through gnuplot (Debian's gnuplot-nox), from progress.csv and the test episodes'
// distributions.csv (the steps binned by `mthrl eval`):
//   fig3_training            TR during training, a moving average, mean +- std over the seeds
//   fig4_acceleration_speed  joint distribution of speed and acceleration in the test episodes
//   fig5_steering_cdd        joint distribution of CDD and steering
//   fig6_ttc                 boxplots of TTC-C and TTC-T
//   fig6_ttc_closing         the same over the steps with TTC below the 10 s cap, where a
//                            neighbour closes in (most steps sit at the cap, collapsing fig6_ttc)
// One curve or panel per method (a sweep's rows). The data and the gnuplot scripts stay in
// DIR/data, so a figure can be restyled by hand. Default DIR: RUN_DIR/plots.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <functional>
#include <stdexcept>

#include "child_process.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "plot_data.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

namespace fs = std::filesystem;
using plot::MethodRuns;
using Joint = metrics::StepDistributions::Joint;
using Ttc = metrics::StepDistributions::Ttc;

struct PlotArgs {
  std::string dir;
  std::string out;
  int window = 20;
};

// A string for a gnuplot script, in double quotes.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string data(const fs::path& dir, const std::string& stem, std::size_t k) {
  return quoted((dir / fmt::format("{}_{}.dat", stem, k)).string());
}

// The script's terminal and output come from the variables `term` and `out` (gnuplot -e).
std::string header(int width, int height) {
  return fmt::format(
      "set terminal term size {},{} font ',10' noenhanced\nset output out\n"
      "set datafile commentschars '#'\n",
      width, height);
}

// Each script draws the methods `shown` (indices into `methods`: those with the figure's data).
using Shown = std::vector<std::size_t>;

// Method k's colour, the same in every figure: 16 that stay apart on white (gnuplot's own eight
// repeat from the ninth method on, and Table II has 14 rows), then the same again.
std::string colour(std::size_t k) {
  static constexpr const char* kColours[] = {
      "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
      "#bcbd22", "#17becf", "#000000", "#00008b", "#8b0000", "#006400", "#ff00ff", "#808000"};
  return fmt::format("rgb '{}'", kColours[k % std::size(kColours)]);
}

std::string training_script(const std::vector<MethodRuns>& methods, const Shown& shown,
                            const fs::path& dir, int window) {
  std::string s = header(1100, 500);  // the key right of the plot, off the curves
  s += fmt::format(
      "set title 'Training: TR, moving average of {} episodes (band: mean +- std over the seeds)'\n"
      "set xlabel 'episode'\nset ylabel 'TR'\nset key outside right top\nset grid\nplot ",
      window);
  for (const std::size_t k : shown) {
    s += fmt::format(
        "{}{} using 1:3:4 with filledcurves fs transparent solid 0.15 lc {} notitle, "
        "'' using 1:2 with lines lw 2 lc {} title {}",
        k == shown.front() ? "" : ", ", data(dir, "training", k), colour(k), colour(k),
        quoted(methods[k].method));
  }
  return s + "\n";
}

std::string joint_script(const std::vector<MethodRuns>& methods, const Shown& shown,
                         const fs::path& dir, const std::string& stem, const std::string& title,
                         Joint joint, const char* xlabel, const char* ylabel) {
  // Panels in rows of at most four.
  const int n = static_cast<int>(shown.size());
  const int columns = std::min(n, 4), rows = (n + 3) / 4;
  const auto [x, y] = metrics::StepDistributions::axes(joint);
  std::string s = header(420 * columns + 80, 400 * rows + 20);
  s += fmt::format(
      "set multiplot layout {},{} title '{}'\nset xrange [{}:{}]\nset yrange [{}:{}]\n"
      "set xlabel '{}'\nset ylabel '{}'\nset cblabel '% of the steps'\n"
      "set palette defined (0 'white', 1 '#9ecae1', 2 '#08519c')\nset logscale cb\n"
      "set cbrange [0.001:100]\n",
      rows, columns, title, x.lo, x.hi, y.lo, y.hi, xlabel, ylabel);
  for (const std::size_t k : shown) {
    s += fmt::format("set title {}\nplot {} using 1:2:($3 > 0 ? $3 : 1/0) with image notitle\n",
                     quoted(methods[k].method), data(dir, stem, k));
  }
  return s + "unset multiplot\n";
}

// "C" for TTC-C, "T" for TTC-T: the end of a box's label.
const char* letter(Ttc which) { return which == Ttc::kCurrent ? "C" : "T"; }

// Fig. 6's boxplots, two per method (TTC-C, TTC-T), from the rows of `stem`_k.dat;
// label(k, which) names method k's box of that TTC.
std::string ttc_script(const Shown& shown, const fs::path& dir, const std::string& stem,
                       const std::string& title,
                       const std::function<std::string(std::size_t, Ttc)>& label) {
  std::string s = header(std::max(500, 160 * static_cast<int>(shown.size()) + 200), 450);
  s += fmt::format(
      "set title {}\nset style fill solid 0.3\nset boxwidth 0.8\n"
      "set ylabel 'TTC [s]'\nset yrange [0:10.5]\nset key off\n",
      quoted(title));
  s += fmt::format("set xrange [0:{}]\nset xtics (", 3 * shown.size());
  for (std::size_t i = 0; i < shown.size(); ++i) {
    s += fmt::format("{}{} {}, {} {}", i == 0 ? "" : ", ", quoted(label(shown[i], Ttc::kCurrent)),
                     3 * i + 1, quoted(label(shown[i], Ttc::kTarget)), 3 * i + 2);
  }
  // Rows "k whisker_low q1 median q3 whisker_high": the box at x = 3 method + k + 1, then its
  // median as a flat candlestick.
  s += ") rotate by -30\nplot ";
  for (std::size_t i = 0; i < shown.size(); ++i) {
    s += fmt::format(
        "{}{} using ({}+$1):3:2:6:5 with candlesticks whiskerbars lc {}, "
        "'' using ({}+$1):4:4:4:4 with candlesticks lt -1",
        i == 0 ? "" : ", ", data(dir, stem, shown[i]), 3 * i + 1, colour(shown[i]), 3 * i + 1);
  }
  return s + "\n";
}

// Writes `script` and runs it for PNG and SVG; returns the figures written.
std::vector<fs::path> render(const std::string& name, const std::string& script,
                             const fs::path& out, const fs::path& data_dir) {
  const fs::path gp = data_dir / (name + ".gp");
  write_file_atomically(gp, script);
  std::vector<fs::path> figures;
  for (const auto& [term, extension] : {std::pair{"pngcairo", "png"}, {"svg", "svg"}}) {
    const fs::path figure = out / fmt::format("{}.{}", name, extension);
    const fs::path log = data_dir / "gnuplot.log";
    int status = 0;
    try {
      status = run_program(
          "gnuplot",
          {"-e", fmt::format("term='{}'; out={}", term, quoted(figure.string())), gp.string()},
          log);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(fmt::format(
          "{} (mthrl plot needs gnuplot: Debian's gnuplot-nox, tools/install-deps.sh)", e.what()));
    }
    if (status != 0) {
      throw std::runtime_error(fmt::format("gnuplot failed on {} (exit status {}); see {}",
                                           gp.string(), status, log.string()));
    }
    figures.push_back(figure);
  }
  return figures;
}

int plot_verb(const PlotArgs& args) {
  if (args.window < 1) throw std::invalid_argument("--window must be at least 1");
  const fs::path dir = args.dir;
  const std::vector<MethodRuns> methods = plot::find_runs(dir);
  const fs::path out = args.out.empty() ? dir / "plots" : fs::path(args.out);
  const fs::path data_dir = out / "data";
  fs::create_directories(data_dir);

  // The methods with a training curve; with test distributions; with test steps below the TTC cap.
  Shown curves, tested, closing;
  // Per method, the share of its test steps with TTC-C and TTC-T below the cap [%].
  std::vector<std::array<double, 2>> closing_share(methods.size());
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const MethodRuns& m = methods[k];
    const auto file = [&](const char* stem) {
      return data_dir / fmt::format("{}_{}.dat", stem, k);
    };
    if (plot::write_training_curve(m, args.window, file("training"))) curves.push_back(k);
    metrics::StepDistributions test;
    if (plot::read_test_distributions(m, test)) {
      tested.push_back(k);
      plot::write_joint_histogram(test, Joint::kAccelerationSpeed, file("acceleration_speed"));
      plot::write_joint_histogram(test, Joint::kSteeringCdd, file("steering_cdd"));
      plot::write_ttc_boxes(test, plot::TtcSteps::kAll, file("ttc"));
      plot::write_ttc_boxes(test, plot::TtcSteps::kBelowCap, file("ttc_closing"));
      closing_share[k] = {test.percent_below_cap(Ttc::kCurrent),
                          test.percent_below_cap(Ttc::kTarget)};
      if (closing_share[k][0] > 0 || closing_share[k][1] > 0) closing.push_back(k);
    }
  }
  std::vector<fs::path> figures;
  const auto add = [&](const std::vector<fs::path>& f) {
    figures.insert(figures.end(), f.begin(), f.end());
  };
  if (!curves.empty()) {
    add(render("fig3_training", training_script(methods, curves, data_dir, args.window), out,
               data_dir));
  }
  if (!tested.empty()) {
    add(render("fig4_acceleration_speed",
               joint_script(methods, tested, data_dir, "acceleration_speed",
                            "Speed and acceleration in the test episodes",
                            Joint::kAccelerationSpeed, "speed [m/s]", "acceleration [m/s^2]"),
               out, data_dir));
    add(render("fig5_steering_cdd",
               joint_script(methods, tested, data_dir, "steering_cdd",
                            "CDD and steering in the test episodes", Joint::kSteeringCdd, "CDD [m]",
                            "steering [rad]"),
               out, data_dir));
    const auto name = [&](std::size_t k, Ttc which) {
      return fmt::format("{} {}", methods[k].method, letter(which));
    };
    add(render("fig6_ttc",
               ttc_script(tested, data_dir, "ttc",
                          "Time to collision in the test episodes (capped at 10 s; whiskers: 1.5 "
                          "IQR)",
                          name),
               out, data_dir));
  }
  if (!closing.empty()) {
    const auto name_and_share = [&](std::size_t k, Ttc which) {
      // %% is gnuplot's: a tic label is a format.
      return fmt::format("{} {} {:.1f}%%", methods[k].method, letter(which),
                         closing_share[k][static_cast<std::size_t>(which)]);
    };
    add(render("fig6_ttc_closing",
               ttc_script(closing, data_dir, "ttc_closing",
                          "TTC of the test steps where a neighbour closes in (below the 10 s cap; "
                          "the labels give their share of the steps)",
                          name_and_share),
               out, data_dir));
  }
  if (figures.empty()) {
    throw std::invalid_argument(
        fmt::format("{}: nothing to plot: no progress.csv with a row, and no "
                    "test/distributions.csv (mthrl eval)",
                    dir.string()));
  }
  for (const fs::path& f : figures) fmt::print("{}\n", f.string());
  // What a figure leaves out, and why.
  const auto left_out = [&](const Shown& shown, const char* figures, const char* why) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      if (std::find(shown.begin(), shown.end(), k) == shown.end())
        names.push_back(methods[k].method);
    }
    if (!names.empty()) fmt::print("({} without {}: {})\n", figures, fmt::join(names, ", "), why);
  };
  left_out(curves, "Fig. 3", "no progress.csv rows");
  left_out(tested, "Figs. 4-6", "no test/distributions.csv; run mthrl eval first");
  if (!tested.empty()) {
    left_out(closing, "fig6_ttc_closing", "no test step with a TTC below the 10 s cap");
  }
  return kExitOk;
}

}  // namespace

Handler add_plot_verb(CLI::App& app, HostContext& /*context*/) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* verb = app.add_subcommand(
      "plot", "Draw the paper's Figs. 3-6 (PNG, SVG) of a run or a sweep with gnuplot");
  verb->add_option("DIR", args->dir, "A run directory (mthrl train) or a sweep directory")
      ->required();
  verb->add_option("--out", args->out, "Where the figures go (default DIR/plots)")
      ->type_name("DIR");
  verb->add_option("--window", args->window,
                   "Episodes of the training curve's moving average (default 20)")
      ->type_name("N");
  return [args] { return plot_verb(*args); };
}

}  // namespace mthrl::host
