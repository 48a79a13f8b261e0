// `mthrl tensorboard RUN_DIR|SWEEP_DIR [--out DIR]`: TensorBoard event files of training runs,
// from their progress.csv (tags train/<column>, step = episode) and eval.csv (tags
// validation/<column>), so that `tensorboard --logdir DIR` shows them. One sub-directory per
// run (a sweep's runs side by side); default DIR: RUN_DIR/tensorboard. Wall times are the run's
// wall_s after the start that progress.csv's modification time implies.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/csv_columns.hpp"
#include "plot_data.hpp"
#include "tfevents.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

namespace fs = std::filesystem;

struct TensorboardArgs {
  std::string dir;
  std::string out;
};

// Seconds since the epoch of `file`'s last modification.
double modified_at(const fs::path& file) {
  const auto since = fs::last_write_time(file).time_since_epoch() -
                     (fs::file_time_type::clock::now().time_since_epoch() -
                      std::chrono::system_clock::now().time_since_epoch());
  return std::chrono::duration<double>(since).count();
}

// The scalars of one log: every column but `skip`, at step `episode`, empty cells left out.
void add_log(tensorboard::EventFile& events, const fs::path& csv, const std::string& prefix,
             const std::vector<std::string>& skip, double start) {
  if (!fs::exists(csv)) return;
  const io::CsvColumns c = io::read_csv_columns(csv, {}, io::EmptyField::kNaN);
  const std::vector<double>& episode = c.at("episode");
  const std::vector<double>& wall = c.at("wall_s");
  for (std::size_t row = 0; row < c.rows(); ++row) {
    for (const std::string& name : c.names()) {
      if (std::find(skip.begin(), skip.end(), name) != skip.end()) continue;
      const double v = c.at(name)[row];
      if (std::isnan(v)) continue;
      events.scalar(prefix + name, static_cast<std::int64_t>(episode[row]), start + wall[row],
                    static_cast<float>(v));
    }
  }
}

int tensorboard_verb(const TensorboardArgs& args) {
  const fs::path dir = args.dir;
  const fs::path out = args.out.empty() ? dir / "tensorboard" : fs::path(args.out);
  int written = 0;
  for (const plot::MethodRuns& m : plot::find_runs(dir)) {
    for (const fs::path& run : m.runs) {
      const fs::path progress = run / "progress.csv";
      if (!fs::exists(progress)) continue;
      const io::CsvColumns wall = io::read_csv_columns(progress, {"wall_s"});
      const double start =
          modified_at(progress) - (wall.rows() > 0 ? wall.at("wall_s").back() : 0.0);
      tensorboard::EventFile events(start);
      add_log(events, progress, "train/", {"episode", "seed", "wall_s"}, start);
      add_log(events, run / "eval.csv", "validation/", {"episode", "episodes", "wall_s"}, start);
      const fs::path target = out / (run == dir ? m.method : run.filename().string());
      fs::create_directories(target);
      write_file_atomically(
          target / fmt::format("events.out.tfevents.{}.mthrl", static_cast<long long>(start)),
          events.bytes());
      ++written;
    }
  }
  if (written == 0) {
    throw std::invalid_argument(fmt::format("{}: no run with a progress.csv", dir.string()));
  }
  fmt::print("{} run(s) -> {}\ntensorboard --logdir {}\n", written, out.string(), out.string());
  return kExitOk;
}

}  // namespace

Handler add_tensorboard_verb(CLI::App& app, HostContext& /*context*/) {
  auto args = std::make_shared<TensorboardArgs>();
  CLI::App* verb = app.add_subcommand(
      "tensorboard", "Write TensorBoard event files of a run's or a sweep's training logs");
  verb->add_option("DIR", args->dir, "A run directory (mthrl train) or a sweep directory")
      ->required();
  verb->add_option("--out", args->out, "Where the event files go (default DIR/tensorboard)")
      ->type_name("DIR");
  return [args] { return tensorboard_verb(*args); };
}

}  // namespace mthrl::host
