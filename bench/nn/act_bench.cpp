// Acting: one forward pass of an MLP on ONE observation (batch 1), as the runner does at every
// control step, against the same network written directly in Eigen in the same run.
//
//   build/bench/nn_act_bench [--benchmark_repetitions=3 --benchmark_report_aggregates_only=true]
//
// The Eigen version (x W + b, then the activation, per layer, into preallocated rows) is what the
// tape-based forward should cost; their ratio shows the tape's overhead at batch 1 (recording
// nodes, checks) and catches a product path that suits batches but not single rows (e.g. packing
// all of W for one row).

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <vector>

#include "mthrl/nn/nn.hpp"
#include "mthrl/rl/rng.hpp"
#include "train_shapes.hpp"

namespace mthrl::nn::bench {
namespace {

Mlp make_actor(const std::vector<int>& widths) {
  rl::Rng rng(1);
  return Mlp(MlpSpec{.widths = widths,
                     .hidden_activation = Activation::kRelu,
                     .output_activation = Activation::kTanh},
             rng);
}

Matrix observation(int size) {
  rl::Rng rng(2);
  Matrix x(1, size);
  for (Eigen::Index i = 0; i < x.size(); ++i) x(0, i) = static_cast<float>(rng.uniform(-1, 1));
  return x;
}

void tape_forward(benchmark::State& state, std::vector<int> widths) {
  Mlp actor = make_actor(widths);
  Matrix x = observation(widths.front());
  Tape tape;
  for (auto _ : state) {
    tape.clear();
    const Var y = actor.forward(tape.input(x));
    benchmark::DoNotOptimize(y.value().data());
    x(0, 0) = y.value()(0, 0);  // a dependence between iterations, as between control steps
  }
}

void eigen_forward(benchmark::State& state, std::vector<int> widths) {
  Mlp actor = make_actor(widths);
  const ParameterList<float>& p = actor.parameters();  // weight, bias, weight, bias, ...
  Matrix x = observation(widths.front());
  std::vector<Matrix> rows;
  for (std::size_t i = 1; i < widths.size(); ++i) rows.emplace_back(1, widths[i]);
  for (auto _ : state) {
    const Matrix* in = &x;
    for (std::size_t l = 0; l < rows.size(); ++l) {
      rows[l].noalias() = *in * p[2 * l]->value;
      rows[l] += p[2 * l + 1]->value;
      if (l + 1 < rows.size()) {
        rows[l] = rows[l].cwiseMax(0.0f);
      } else {
        rows[l] = rows[l].array().tanh().matrix();
      }
      in = &rows[l];
    }
    benchmark::DoNotOptimize(rows.back().data());
    x(0, 0) = rows.back()(0, 0);
  }
}

}  // namespace
}  // namespace mthrl::nn::bench

int main(int argc, char** argv) {
  using namespace mthrl::nn::bench;
  benchmark::Initialize(&argc, argv);
  for (const auto& widths : kShapes) {
    benchmark::RegisterBenchmark(fmt::format("tape/{}", shape_name(widths)).c_str(), tape_forward,
                                 widths);
    benchmark::RegisterBenchmark(fmt::format("eigen/{}", shape_name(widths)).c_str(), eigen_forward,
                                 widths);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
