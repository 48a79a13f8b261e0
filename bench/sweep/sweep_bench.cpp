// The scaling of `mthrl sweep` on local workers: the wall time of a sweep with 1 worker and with
// 2, and the scaling efficiency serial / (2 x two workers). Target: >= 90% on 2 cores. Three
// workloads: configs/sweeps/smoke.yaml (2 methods x 2 seeds: 4 uneven runs for 2 workers),
// bench/sweep/scaling.yaml (the same runs over 4 seeds: 8 runs, as a real sweep has more runs
// than workers) and bench/sweep/scaling16.yaml (over 8 seeds: 16 runs).
//
// Two counters tell the losses apart: occupancy, the sum of the runs' own wall times over
// 2 x the sweep's (below 1: a worker idle, from uneven runs or the sweep's own overhead), and
// slowdown, the runs' summed wall time with 2 workers over that with 1 (above 1: the runs slow
// each other down, sharing the cores, caches and memory bandwidth, or other load).
//
//   build/release/bench/sweep_bench --benchmark_repetitions=3
//
// Each iteration runs the whole sweep afresh into a scratch sweep directory (the runs are child
// processes, so the time is wall time, not this thread's CPU time).

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;

struct SweepTime {
  double wall_s = 0;  // the whole sweep
  double runs_s = 0;  // the sum of its runs' own wall times (their sweep-run.yaml)
};

double runs_seconds(const fs::path& out) {
  double total = 0;
  for (const auto& run : fs::directory_iterator(out / "runs")) {
    std::ifstream stamp(run.path() / "sweep-run.yaml");
    for (std::string line; std::getline(stamp, line);) {
      if (line.starts_with("wall_s: ")) total += std::stod(line.substr(8));
    }
  }
  return total;
}

SweepTime sweep_time(const fs::path& sweep, int workers) {
  const fs::path out = fs::temp_directory_path() / fmt::format("mthrl_sweep_bench_{}", workers);
  fs::remove_all(out);
  const std::string command = fmt::format(
      "env -u MTHRL_PLUGIN_PATH '{}' sweep '{}' --workers {} --out '{}' >/dev/null 2>&1",
      MTHRL_HOST, sweep.string(), workers, out.string());
  const auto start = std::chrono::steady_clock::now();
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  const SweepTime time{
      .wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
      .runs_s = runs_seconds(out)};
  fs::remove_all(out);
  return time;
}

void sweep_scaling(benchmark::State& state, const char* file) {
  const fs::path sweep = fs::path(MTHRL_SOURCE_DIR) / file;
  SweepTime serial, parallel;
  for (auto _ : state) {
    const SweepTime one = sweep_time(sweep, 1);
    const SweepTime two = sweep_time(sweep, 2);
    serial.wall_s += one.wall_s;
    serial.runs_s += one.runs_s;
    parallel.wall_s += two.wall_s;
    parallel.runs_s += two.runs_s;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["serial_s"] = serial.wall_s / n;
  state.counters["workers2_s"] = parallel.wall_s / n;
  state.counters["efficiency"] = serial.wall_s / (2 * parallel.wall_s);
  state.counters["occupancy"] = parallel.runs_s / (2 * parallel.wall_s);
  state.counters["slowdown"] = parallel.runs_s / serial.runs_s;
}
BENCHMARK_CAPTURE(sweep_scaling, smoke, "configs/sweeps/smoke.yaml")
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(sweep_scaling, eight_runs, "bench/sweep/scaling.yaml")
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(sweep_scaling, sixteen_runs, "bench/sweep/scaling16.yaml")
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
