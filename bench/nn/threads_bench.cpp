// Why the nets run on one thread (docs/nn.md): a train step of the shapes written
// directly in Eigen, whose GEMM can use OpenMP threads, timed three ways in the same run:
//
//   one_thread   Eigen::setNbThreads(1): the step on one core;
//   two_threads  Eigen::setNbThreads(2): the same step with its GEMMs split over two threads;
//   two_runs     two independent single-threaded steps at once, one per core (parallelism across
//                runs, as a sweep does): the time of one step in each.
//
//   build/bench/nn_threads_bench [--benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true]
//
// Built only when CMake finds OpenMP (GCC's libgomp); the nn library itself never threads. Times
// are wall-clock (several threads): run it on an otherwise idle machine with at least 2 cores.
// Counter steps_per_s is the machine's total throughput: one step per time for the first two,
// two for two_runs.

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <malloc.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "train_shapes.hpp"

namespace mthrl::nn::bench {
namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Forward (ReLU hidden layers, linear output), MSE gradient, backward and an SGD step, into
// buffers allocated once: only the GEMMs and a few element-wise passes run per step.
class EigenStep {
 public:
  EigenStep(const std::vector<int>& widths, int batch) : x_(Matrix::Random(batch, widths[0])) {
    for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
      w_.push_back(Matrix::Random(widths[l], widths[l + 1]) / std::sqrt(float(widths[l])));
      dw_.emplace_back(widths[l], widths[l + 1]);
      y_.emplace_back(batch, widths[l + 1]);
      dy_.emplace_back(batch, widths[l + 1]);
    }
    target_ = Matrix::Zero(batch, widths.back());
  }

  void run() {
    const std::size_t layers = w_.size();
    for (std::size_t l = 0; l < layers; ++l) {
      y_[l].noalias() = (l == 0 ? x_ : y_[l - 1]) * w_[l];
      if (l + 1 < layers) y_[l] = y_[l].cwiseMax(0.0f);
    }
    dy_.back() = (y_.back() - target_) * (2.0f / static_cast<float>(target_.size()));
    for (std::size_t l = layers; l-- > 0;) {
      dw_[l].noalias() = (l == 0 ? x_ : y_[l - 1]).transpose() * dy_[l];
      if (l > 0) {
        dy_[l - 1].noalias() = dy_[l] * w_[l].transpose();
        dy_[l - 1] = (y_[l - 1].array() > 0.0f).select(dy_[l - 1], 0.0f);
      }
      w_[l] -= 1e-6f * dw_[l];
    }
  }

 private:
  Matrix x_, target_;
  std::vector<Matrix> w_, dw_, y_, dy_;
};

void step_in_threads(benchmark::State& state, std::vector<int> widths, int batch, int threads) {
  Eigen::setNbThreads(threads);
  EigenStep step(widths, batch);
  for (auto _ : state) step.run();
  Eigen::setNbThreads(1);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void two_runs(benchmark::State& state, std::vector<int> widths, int batch) {
  Eigen::setNbThreads(1);
  EigenStep mine(widths, batch), other(widths, batch);
  // The other run steps for as long as this one is timed.
  std::atomic<bool> stop = false;
  std::thread neighbour([&] {
    while (!stop.load(std::memory_order_relaxed)) other.run();
  });
  for (auto _ : state) mine.run();
  stop = true;
  neighbour.join();
  state.counters["steps_per_s"] = benchmark::Counter(2.0 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}

}  // namespace
}  // namespace mthrl::nn::bench

int main(int argc, char** argv) {
  using namespace mthrl::nn::bench;
  // Eigen's GEMM allocates its blocking buffers on every call (256x256 operands exceed its stack
  // limit); keep glibc from mapping and unmapping them each time, which made runs erratic (up to
  // 3x slower at 256 x 256 x 256).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  benchmark::Initialize(&argc, argv);
  for (const auto& widths : kShapes) {
    for (const int batch : kBatches) {
      const std::string name = fmt::format("{}/{}", shape_name(widths), batch);
      for (const int threads : {1, 2}) {
        benchmark::RegisterBenchmark(
            fmt::format("{}/{}", threads == 1 ? "one_thread" : "two_threads", name).c_str(),
            step_in_threads, widths, batch, threads)
            ->UseRealTime()
            ->Unit(benchmark::kMicrosecond);
      }
      benchmark::RegisterBenchmark(fmt::format("two_runs/{}", name).c_str(), two_runs, widths,
                                   batch)
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
