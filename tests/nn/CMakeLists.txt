mthrl_add_test(nn_test
               SOURCES archive_test.cpp
                       determinism_test.cpp
                       mlp_test.cpp
                       ops_gradient_test.cpp
                       optimizer_test.cpp
                       tape_test.cpp)
# Eigen's AVX-512 kernels trip GCC 12's -Wmaybe-uninitialized (GCC bug 105593), see
# core/src/nn/sources.cmake.
target_compile_options(nn_test PRIVATE -Wno-maybe-uninitialized)
# The GEMM of the layer products is internal to core (core/src/nn): its unit test includes the
# header directly and compiles it with the same flags.
mthrl_add_test(nn_gemm_test SOURCES gemm_test.cpp)
target_include_directories(nn_gemm_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src/nn)
target_compile_options(nn_gemm_test PRIVATE -Wno-maybe-uninitialized)
