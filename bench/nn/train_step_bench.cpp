// One train step (forward + backward + Adam) of the nn library on one thread, against this
// machine's Eigen GEMM peak, against the square-GEMM speed of the library's own GEMM and,
// optionally, against libtorch.
//
//   build-nn/bench/nn_train_step_bench [--benchmark_repetitions=3 ...]
//
// The GEMM peaks are measured again right before every timed run, so that each fraction of peak
// compares two measurements taken under the same load (the machine may be shared), and the
// libtorch run of each workload follows ours directly for the same reason. After the
// benchmarks, one line per workload: the fastest run, its GFLOP/s, its fractions of both peaks
// measured next to it and, with libtorch, libtorch's fastest time divided by ours.

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "mthrl/nn/nn.hpp"
#include "support/thread_clock.hpp"
#include "train_shapes.hpp"
#ifdef MTHRL_WITH_LIBTORCH
#include "libtorch_step.hpp"
#include "mthrl/rl/rng.hpp"
#endif

namespace mthrl::nn::bench {
namespace {

using mthrl_bench::thread_seconds;

Matrix uniform(int rows, int cols, rl::Rng& rng) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

// GFLOP/s of the best of several bursts of square float GEMMs C = A B (row-major, one thread) at
// the sizes where Eigen is fastest, with Eigen (the peak the target refers to) and with
// the library's own GEMM through nn::matmul (the ceiling of what a train step can reach here).
struct Peaks {
  double eigen = 0;
  double own = 0;
};

Peaks measure_gemm_peaks() {
  rl::Rng rng(7);
  Peaks peaks;
  Tape tape;
  for (const int n : {256, 512}) {
    const Matrix a = uniform(n, n, rng);
    const Matrix b = uniform(n, n, rng);
    Matrix c(n, n);
    const int reps = std::max(2, (1 << 27) / (n * n * n));
    const auto best_burst = [&](double& peak, const auto& product) {
      for (int burst = 0; burst < 5; ++burst) {
        const double start = thread_seconds();
        for (int r = 0; r < reps; ++r) product();
        peak = std::max(peak, 2.0 * n * n * n * reps / (thread_seconds() - start) * 1e-9);
      }
    };
    best_burst(peaks.eigen, [&] {
      c.noalias() = a * b;
      benchmark::DoNotOptimize(c.data());
    });
    // Frozen parameters: the tape uses their values in place (no input copies) and records no
    // gradient buffers.
    Parameter pa("a", n, n), pb("b", n, n);
    pa.value = a;
    pb.value = b;
    pa.frozen = pb.frozen = true;
    best_burst(peaks.own, [&] {
      tape.clear();
      const Var product = matmul(tape.param(pa), tape.param(pb));
      benchmark::DoNotOptimize(product.value().data());
    });
  }
  return peaks;
}

void mthrl_train_step(benchmark::State& state, std::vector<int> widths, int batch) {
  rl::Rng rng(1);
  Mlp net(MlpSpec{.widths = widths}, rng);
  Adam adam(net.parameters(), AdamOptions{.lr = LrSchedule::constant(1e-4)});
  const Matrix x = uniform(batch, widths.front(), rng);
  const Matrix target = uniform(batch, widths.back(), rng);
  Tape tape;
  const Peaks peaks = measure_gemm_peaks();
  for (auto _ : state) {
    tape.clear();
    const Var loss = mse(net.forward(tape.input(x)), tape.input(target));
    adam.zero_grad();
    tape.backward(loss);
    adam.step();
  }
  const double gflop = train_step_flops(widths, batch) * 1e-9;
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["GFLOPs"] = benchmark::Counter(gflop * iterations, benchmark::Counter::kIsRate);
  state.counters["of_peak"] =
      benchmark::Counter(gflop * iterations / peaks.eigen, benchmark::Counter::kIsRate);
  state.counters["peak"] = peaks.eigen;
  state.counters["own_peak"] = peaks.own;
}

// The fastest run of each benchmark (CPU time per step) and the peak measured next to it.
struct Best {
  double seconds = 0;
  double peak = 0;
  double own_peak = 0;
};

class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      // Single runs, or the medians when only aggregates are reported.
      if (run.run_type != Run::RT_Iteration && run.aggregate_name != "median") continue;
      if (run.iterations == 0) continue;
      const double seconds =
          run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      const auto counter = [&](const char* name) {
        const auto it = run.counters.find(name);
        return it == run.counters.end() ? 0.0 : it->second.value;
      };
      const Best here{seconds, counter("peak"), counter("own_peak")};
      auto [it, inserted] = best_.emplace(run.run_name.str(), here);
      if (!inserted && seconds < it->second.seconds) it->second = here;
    }
  }
  const std::map<std::string, Best>& best() const { return best_; }

 private:
  std::map<std::string, Best> best_;
};

void print_summary(const std::map<std::string, Best>& best) {
  fmt::print("\n{:<16} {:>5} {:>9} {:>8} {:>11} {:>8} {:>10} {:>7} {:>12}\n", "widths", "batch",
             "ms/step", "GFLOP/s", "GEMM peak", "of peak", "own peak", "of own", "libtorch/us");
  for (const auto& widths : kShapes) {
    for (const int batch : kBatches) {
      const std::string key = fmt::format("{}/{}", shape_name(widths), batch);
      const auto ours = best.find(fmt::format("mthrl/{}", key));
      if (ours == best.end()) continue;
      const double gflops = train_step_flops(widths, batch) / ours->second.seconds * 1e-9;
      const auto torch = best.find(fmt::format("libtorch/{}", key));
      const std::string ratio =
          torch == best.end() ? "-"
                              : fmt::format("{:.2f}", torch->second.seconds / ours->second.seconds);
      const Best& b = ours->second;
      fmt::print("{:<16} {:>5} {:>9.3f} {:>8.1f} {:>11.1f} {:>7.0f}% {:>10.1f} {:>6.0f}% {:>12}\n",
                 shape_name(widths), batch, b.seconds * 1e3, gflops, b.peak, 100 * gflops / b.peak,
                 b.own_peak, 100 * gflops / b.own_peak, ratio);
    }
  }
}

}  // namespace
}  // namespace mthrl::nn::bench

int main(int argc, char** argv) {
  using namespace mthrl::nn::bench;
  benchmark::Initialize(&argc, argv);
  for (const auto& widths : kShapes) {
    for (const int batch : kBatches) {
      benchmark::RegisterBenchmark(fmt::format("mthrl/{}/{}", shape_name(widths), batch).c_str(),
                                   mthrl_train_step, widths, batch)
          ->Unit(benchmark::kMicrosecond);
#ifdef MTHRL_WITH_LIBTORCH
      register_libtorch_benchmark(widths, batch);
#endif
    }
  }
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_summary(reporter.best());
  benchmark::Shutdown();
  return 0;
}
