# Sources of the nn library (own autodiff MLP), included by core/CMakeLists.txt.
set(mthrl_nn_sources
    src/nn/activation.cpp
    src/nn/adam.cpp
    src/nn/archive.cpp
    src/nn/grad_clip.cpp
    src/nn/init.cpp
    src/nn/lr_schedule.cpp
    src/nn/mlp.cpp
    src/nn/ops_binary.cpp
    src/nn/ops_linear.cpp
    src/nn/ops_loss.cpp
    src/nn/ops_reduce.cpp
    src/nn/ops_shape.cpp
    src/nn/ops_unary.cpp
    src/nn/optimizer.cpp
    src/nn/sgd.cpp
    src/nn/tape.cpp
    src/nn/target_update.cpp)
list(APPEND MTHRL_NN_SOURCES ${mthrl_nn_sources})
# Networks are single-threaded by design (docs/nn.md): Eigen must never start threads here, even
# if a build adds -fopenmp.
# GCC 12 reports false "may be used uninitialized" warnings inside its own avx512fintrin.h when
# Eigen's AVX-512 kernels are inlined (GCC bug 105593); they say nothing about this code.
set_source_files_properties(${mthrl_nn_sources} PROPERTIES COMPILE_DEFINITIONS EIGEN_DONT_PARALLELIZE
                            COMPILE_OPTIONS -Wno-maybe-uninitialized)
