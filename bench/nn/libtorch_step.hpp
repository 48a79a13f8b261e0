#pragma once
// The libtorch comparison (built with -DMTHRL_WITH_LIBTORCH=ON only).

namespace mthrl::nn::bench {

// Registers "libtorch/<shape>/<batch>" for every workload of train_shapes.hpp, on one thread.
void register_libtorch_benchmarks();

}  // namespace mthrl::nn::bench
