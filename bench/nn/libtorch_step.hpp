#pragma once

#include <vector>
// The libtorch comparison (built with -DMTHRL_WITH_LIBTORCH=ON only).

namespace mthrl::nn::bench {

// Registers "libtorch/<widths>/<batch>": the same train step in libtorch, on one thread.
void register_libtorch_benchmark(const std::vector<int>& widths, int batch);

}  // namespace mthrl::nn::bench
