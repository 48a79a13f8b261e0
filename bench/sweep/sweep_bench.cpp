// The scaling of `mthrl sweep` on local workers: the wall time of configs/sweeps/smoke.yaml (2
// methods x 2 seeds) with 1 worker and with 2, and the scaling efficiency
// serial / (2 x two workers). Target: >= 90% on 2 cores.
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
#include <stdexcept>

namespace {

namespace fs = std::filesystem;

double sweep_seconds(int workers) {
  const fs::path out = fs::temp_directory_path() / fmt::format("mthrl_sweep_bench_{}", workers);
  fs::remove_all(out);
  const std::string command = fmt::format(
      "env -u MTHRL_PLUGIN_PATH '{}' sweep '{}' --workers {} --out '{}' >/dev/null 2>&1",
      MTHRL_HOST, (fs::path(MTHRL_SOURCE_DIR) / "configs" / "sweeps" / "smoke.yaml").string(),
      workers, out.string());
  const auto start = std::chrono::steady_clock::now();
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::remove_all(out);
  return seconds;
}

void BM_SmokeSweepScaling(benchmark::State& state) {
  double serial = 0, parallel = 0;
  for (auto _ : state) {
    serial += sweep_seconds(1);
    parallel += sweep_seconds(2);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["serial_s"] = serial / n;
  state.counters["workers2_s"] = parallel / n;
  state.counters["efficiency"] = serial / (2 * parallel);
}
BENCHMARK(BM_SmokeSweepScaling)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
