// `mthrl plot RUN_DIR|SWEEP_DIR [--out DIR] [--window N]`: the paper's Figs. 3-6 as PNG and SVG
// through gnuplot (Debian's gnuplot-nox), from progress.csv and the test episodes' steps.csv:
//   fig3_training            TR during training, a moving average, with the seeds' band
//   fig4_acceleration_speed  joint distribution of speed and acceleration in the test episodes
//   fig5_steering_cdd        joint distribution of CDD and steering
//   fig6_ttc                 boxplots of TTC-C and TTC-T
// One curve or panel per method (a sweep's rows). The data and the gnuplot scripts stay in
// DIR/data, so a figure can be restyled by hand. Default DIR: RUN_DIR/plots.

#include <fmt/format.h>

#include <stdexcept>

#include "child_process.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "plot_data.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

namespace fs = std::filesystem;
using plot::Axis;
using plot::MethodRuns;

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

std::string training_script(const std::vector<MethodRuns>& methods, const fs::path& dir,
                            int window) {
  std::string s = header(900, 500);
  s += fmt::format(
      "set title 'Training: TR, moving average of {} episodes (band: min to max over the seeds)'\n"
      "set xlabel 'episode'\nset ylabel 'TR'\nset key left top\nset grid\nplot ",
      window);
  for (std::size_t k = 0; k < methods.size(); ++k) {
    s += fmt::format(
        "{}{} using 1:3:4 with filledcurves fs transparent solid 0.2 lc {} notitle, "
        "'' using 1:2 with lines lw 2 lc {} title {}",
        k == 0 ? "" : ", ", data(dir, "training", k), k + 1, k + 1, quoted(methods[k].method));
  }
  return s + "\n";
}

std::string joint_script(const std::vector<MethodRuns>& methods, const fs::path& dir,
                         const std::string& stem, const std::string& title, Axis x, Axis y,
                         const char* xlabel, const char* ylabel) {
  const int n = static_cast<int>(methods.size());
  std::string s = header(420 * n + 80, 420);
  s += fmt::format(
      "set multiplot layout 1,{} title '{}'\nset xrange [{}:{}]\nset yrange [{}:{}]\n"
      "set xlabel '{}'\nset ylabel '{}'\nset cblabel '% of the steps'\n"
      "set palette defined (0 'white', 1 '#9ecae1', 2 '#08519c')\nset logscale cb\n",
      n, title, x.lo, x.hi, y.lo, y.hi, xlabel, ylabel);
  for (std::size_t k = 0; k < methods.size(); ++k) {
    s += fmt::format("set title {}\nplot {} using 1:2:($3 > 0 ? $3 : 1/0) with image notitle\n",
                     quoted(methods[k].method), data(dir, stem, k));
  }
  return s + "unset multiplot\n";
}

std::string ttc_script(const std::vector<MethodRuns>& methods, const fs::path& dir) {
  std::string s = header(std::max(500, 160 * static_cast<int>(methods.size()) + 200), 450);
  s += "set title 'Time to collision in the test episodes (capped at 10 s)'\n"
       "set style data boxplot\nset style boxplot nooutliers\nset style fill solid 0.3\n"
       "set ylabel 'TTC [s]'\nset yrange [0:10.5]\nset key off\n";
  s += fmt::format("set xrange [0:{}]\nset xtics (", 3 * methods.size());
  for (std::size_t k = 0; k < methods.size(); ++k) {
    s += fmt::format("{}{} {}, {} {}", k == 0 ? "" : ", ", quoted(methods[k].method + " C"),
                     3 * k + 1, quoted(methods[k].method + " T"), 3 * k + 2);
  }
  s += ") rotate by -30\nplot ";
  for (std::size_t k = 0; k < methods.size(); ++k) {
    s += fmt::format("{}{} using ({}):1 lc {}, '' using ({}):2 lc {}", k == 0 ? "" : ", ",
                     data(dir, "ttc", k), 3 * k + 1, k + 1, 3 * k + 2, k + 1);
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

  bool training = true, steps = true;
  const Axis speed{"speed", 0, 40}, acceleration{"acceleration", -3, 3};
  const Axis cdd{"CDD", 0, 2}, steering{"steering", -0.3, 0.3};
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const MethodRuns& m = methods[k];
    const auto file = [&](const char* stem) {
      return data_dir / fmt::format("{}_{}.dat", stem, k);
    };
    training = plot::write_training_curve(m, args.window, file("training")) && training;
    plot::TestSteps test;
    if (!plot::read_test_steps(m, test)) {
      steps = false;
    } else if (steps) {
      plot::write_joint_histogram(test, speed, acceleration, 40, file("acceleration_speed"));
      plot::write_joint_histogram(test, cdd, steering, 40, file("steering_cdd"));
      plot::write_ttc(test, file("ttc"));
    }
  }
  std::vector<fs::path> figures;
  const auto add = [&](const std::vector<fs::path>& f) {
    figures.insert(figures.end(), f.begin(), f.end());
  };
  if (training) {
    add(render("fig3_training", training_script(methods, data_dir, args.window), out, data_dir));
  }
  if (steps) {
    add(render("fig4_acceleration_speed",
               joint_script(methods, data_dir, "acceleration_speed",
                            "Speed and acceleration in the test episodes", speed, acceleration,
                            "speed [m/s]", "acceleration [m/s^2]"),
               out, data_dir));
    add(render(
        "fig5_steering_cdd",
        joint_script(methods, data_dir, "steering_cdd", "CDD and steering in the test episodes",
                     cdd, steering, "CDD [m]", "steering [rad]"),
        out, data_dir));
    add(render("fig6_ttc", ttc_script(methods, data_dir), out, data_dir));
  }
  if (figures.empty()) {
    throw std::invalid_argument(fmt::format(
        "{}: nothing to plot: no progress.csv with a row, and no test/steps.csv (mthrl eval)",
        dir.string()));
  }
  for (const fs::path& f : figures) fmt::print("{}\n", f.string());
  if (!training) fmt::print("(no training curve: a run has no progress.csv rows)\n");
  if (!steps) fmt::print("(no Figs. 4-6: a run has no test/steps.csv; run mthrl eval first)\n");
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
