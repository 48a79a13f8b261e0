#pragma once
// The train-step workloads of issue 4, shared by the mthrl and the libtorch benchmarks.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mthrl::nn::bench {

// Layer widths, input first: the actor/critic sizes of the paper's prototype and of TD3.
inline const std::vector<std::vector<int>> kShapes = {{64, 256, 256, 2}, {42, 256, 128, 2}};
inline const std::vector<int> kBatches = {64, 128, 256};

inline std::string shape_name(const std::vector<int>& widths) {
  return fmt::format("{}", fmt::join(widths, "-"));
}

// Multiply-add work of forward + backward: per layer 2*B*in*out for the output, as much for the
// weight gradient, and as much again for the input gradient of every layer but the first (its
// input is data). Bias, activation, loss and Adam are not counted: they are what the fraction of
// GEMM peak charges as overhead.
inline double train_step_flops(const std::vector<int>& widths, int batch) {
  double flops = 0;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    const double gemm = 2.0 * batch * widths[i] * widths[i + 1];
    flops += (i == 0 ? 2 : 3) * gemm;
  }
  return flops;
}

}  // namespace mthrl::nn::bench
