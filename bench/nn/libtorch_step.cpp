// The same train step in libtorch: Linear+ReLU layers, MSE loss, Adam, one intra-op thread.

#include "libtorch_step.hpp"

#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "train_shapes.hpp"

namespace mthrl::nn::bench {
namespace {

void libtorch_train_step(benchmark::State& state, std::vector<int> widths, int batch) {
  torch::set_num_threads(1);
  torch::manual_seed(1);
  torch::nn::Sequential net;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    net->push_back(torch::nn::Linear(widths[i], widths[i + 1]));
    if (i + 2 < widths.size()) net->push_back(torch::nn::ReLU());
  }
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
  const torch::Tensor x = torch::randn({batch, widths.front()});
  const torch::Tensor target = torch::randn({batch, widths.back()});
  for (auto _ : state) {
    adam.zero_grad();
    torch::Tensor loss = torch::mse_loss(net->forward(x), target);
    loss.backward();
    adam.step();
  }
  const double flops = train_step_flops(widths, batch);
  state.counters["GFLOPs"] = benchmark::Counter(
      flops * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

void register_libtorch_benchmark(const std::vector<int>& widths, int batch) {
  benchmark::RegisterBenchmark(fmt::format("libtorch/{}/{}", shape_name(widths), batch).c_str(),
                               libtorch_train_step, widths, batch)
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace mthrl::nn::bench
