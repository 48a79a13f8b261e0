# The nn train-step benchmark. -DMTHRL_WITH_LIBTORCH=ON adds the same workloads in libtorch
# (Debian's libtorch-dev); the default build and CI never need it.
set(nn_bench_sources train_step_bench.cpp)
if(MTHRL_WITH_LIBTORCH)
  find_package(Torch REQUIRED)
  list(APPEND nn_bench_sources libtorch_step.cpp)
endif()
mthrl_add_bench(nn_train_step_bench SOURCES ${nn_bench_sources})
# Eigen's AVX-512 kernels trip GCC 12's -Wmaybe-uninitialized (GCC bug 105593); one thread only.
target_compile_options(nn_train_step_bench PRIVATE -Wno-maybe-uninitialized)
target_compile_definitions(nn_train_step_bench PRIVATE EIGEN_DONT_PARALLELIZE)
if(MTHRL_WITH_LIBTORCH)
  target_link_libraries(nn_train_step_bench PRIVATE ${TORCH_LIBRARIES})
  target_compile_definitions(nn_train_step_bench PRIVATE MTHRL_WITH_LIBTORCH)
endif()

# Acting: the forward pass on one observation, against the same net written in Eigen.
mthrl_add_bench(nn_act_bench SOURCES act_bench.cpp)
target_compile_options(nn_act_bench PRIVATE -Wno-maybe-uninitialized)
target_compile_definitions(nn_act_bench PRIVATE EIGEN_DONT_PARALLELIZE)

# Threads against one thread and against two single-threaded runs (docs/nn.md, "Why one thread"),
# with Eigen's OpenMP GEMM; only where CMake finds OpenMP.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  mthrl_add_bench(nn_threads_bench SOURCES threads_bench.cpp LIBS OpenMP::OpenMP_CXX)
  target_compile_options(nn_threads_bench PRIVATE -Wno-maybe-uninitialized)
endif()
