// One train step (forward + backward + Adam) of the nn library on one thread, against this
// machine's Eigen GEMM peak measured in the same run and, optionally, against libtorch.
//
//   build-nn/bench/nn_train_step_bench [--benchmark_repetitions=5 ...]
//
// After the benchmarks it prints one line per workload: time, GFLOP/s, the fraction of the GEMM
// peak and, with libtorch, libtorch's time divided by ours.

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <ctime>
#include <map>
#include <random>

#include "mthrl/nn/nn.hpp"
#include "train_shapes.hpp"
#ifdef MTHRL_WITH_LIBTORCH
#include "libtorch_step.hpp"
#endif

namespace mthrl::nn::bench {
namespace {

// CPU time of this thread, the clock of the summary (see SummaryReporter).
double thread_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// GFLOP/s of the best square float GEMM C = A B (row-major, Eigen, one thread), best of 5 runs.
double measure_gemm_peak() {
  double peak = 0;
  for (const int n : {256, 384, 512}) {
    const Matrix a = Matrix::Random(n, n);
    const Matrix b = Matrix::Random(n, n);
    Matrix c(n, n);
    const int reps = std::max(4, (1 << 29) / (n * n * n));
    for (int run = 0; run < 5; ++run) {
      const double start = thread_seconds();
      for (int r = 0; r < reps; ++r) {
        c.noalias() = a * b;
        benchmark::DoNotOptimize(c.data());
      }
      const double seconds = thread_seconds() - start;
      peak = std::max(peak, 2.0 * n * n * n * reps / seconds * 1e-9);
    }
  }
  return peak;
}

double g_peak_gflops = 0;

void mthrl_train_step(benchmark::State& state, std::vector<int> widths, int batch) {
  std::mt19937_64 rng(1);
  Mlp net(MlpSpec{.widths = widths}, rng);
  Adam adam(net.parameters(), AdamOptions{.lr = LrSchedule::constant(1e-4)});
  const Matrix x = Matrix::Random(batch, widths.front());
  const Matrix target = Matrix::Random(batch, widths.back());
  Tape tape;
  for (auto _ : state) {
    tape.clear();
    const Var loss = mse(net.forward(tape.input(x)), tape.input(target));
    adam.zero_grad();
    tape.backward(loss);
    adam.step();
  }
  const double flops = train_step_flops(widths, batch) * static_cast<double>(state.iterations());
  state.counters["GFLOPs"] = benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsRate);
  state.counters["of_peak"] =
      benchmark::Counter(flops * 1e-9 / g_peak_gflops, benchmark::Counter::kIsRate);
}

// Keeps the fastest CPU time per benchmark name (over repetitions) for the summary. CPU time,
// not wall time: single-threaded, they agree on an idle machine, and CPU time does not count
// the time other processes on a shared machine take the core away.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      const double seconds = run.cpu_accumulated_time / static_cast<double>(run.iterations);
      auto [it, inserted] = best_.emplace(run.benchmark_name(), seconds);
      if (!inserted) it->second = std::min(it->second, seconds);
    }
  }
  const std::map<std::string, double>& best() const { return best_; }

 private:
  std::map<std::string, double> best_;
};

void print_summary(const std::map<std::string, double>& best) {
  fmt::print("\nEigen GEMM peak (float, one thread): {:.1f} GFLOP/s\n", g_peak_gflops);
  fmt::print("{:<18} {:>5} {:>10} {:>8} {:>8} {:>12}\n", "widths", "batch", "ms/step", "GFLOP/s",
             "of peak", "libtorch/us");
  for (const auto& widths : kShapes) {
    for (const int batch : kBatches) {
      const std::string key = fmt::format("{}/{}", shape_name(widths), batch);
      const auto ours = best.find(fmt::format("mthrl/{}", key));
      if (ours == best.end()) continue;
      const double gflops = train_step_flops(widths, batch) / ours->second * 1e-9;
      const auto torch = best.find(fmt::format("libtorch/{}", key));
      const std::string ratio =
          torch == best.end() ? "-" : fmt::format("{:.2f}", torch->second / ours->second);
      fmt::print("{:<18} {:>5} {:>10.3f} {:>8.1f} {:>7.0f}% {:>12}\n", shape_name(widths), batch,
                 ours->second * 1e3, gflops, 100 * gflops / g_peak_gflops, ratio);
    }
  }
}

}  // namespace
}  // namespace mthrl::nn::bench

int main(int argc, char** argv) {
  using namespace mthrl::nn::bench;
  benchmark::Initialize(&argc, argv);
  g_peak_gflops = measure_gemm_peak();
  for (const auto& widths : kShapes) {
    for (const int batch : kBatches) {
      benchmark::RegisterBenchmark(fmt::format("mthrl/{}/{}", shape_name(widths), batch).c_str(),
                                   mthrl_train_step, widths, batch)
          ->Unit(benchmark::kMicrosecond);
    }
  }
#ifdef MTHRL_WITH_LIBTORCH
  register_libtorch_benchmarks();
#endif
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_summary(reporter.best());
  benchmark::Shutdown();
  return 0;
}
