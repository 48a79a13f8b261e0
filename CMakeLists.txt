cmake_minimum_required(VERSION 3.25)
project(mthrl VERSION 0.1.0 LANGUAGES CXX)

# Build tree mirrors the install tree: bin/mthrl, lib/libmthrl_core.so, lib/mthrl/plugins/*.so.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(MTHRL_PLUGIN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/mthrl/plugins)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MTHRL_NATIVE "Compile for the build machine (-march=native); off for portable binaries" ON)
option(MTHRL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MTHRL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MTHRL_WITH_LIBTORCH "Build the opt-in libtorch comparison benchmark" OFF)
option(MTHRL_PYTHON "Build the Python module mthrl_highway (pybind11; docs/python.md)" OFF)
option(MTHRL_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; tools/run-fuzz.sh)" OFF)
option(MTHRL_PORTABLE_NUMERICS
       "The same numbers on every x86-64 machine: no -march=native, no floating-point contraction \
(the determinism hash test compares its checked-in hash only then)" OFF)
if(MTHRL_PORTABLE_NUMERICS AND MTHRL_NATIVE)
  message(FATAL_ERROR "MTHRL_PORTABLE_NUMERICS=ON needs MTHRL_NATIVE=OFF")
endif()

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(Ceres REQUIRED)
find_package(CLI11 REQUIRED)
# Optional: the Open MPI backend of `mthrl sweep` (without it, sweeps run on local workers and as
# Slurm arrays).
find_package(MPI COMPONENTS CXX)

include(cmake/MthrlModule.cmake)

if(MTHRL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(MTHRL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
if(MTHRL_PYTHON)
  enable_testing()  # python/ registers its unittest suite with ctest
endif()

add_subdirectory(core)
if(MTHRL_BUILD_TESTS OR MTHRL_BUILD_BENCH)
  add_subdirectory(testing)  # test doubles for tests and benchmarks, not part of the SDK
endif()
add_subdirectory(plugins)
if(MTHRL_PYTHON)
  if(NOT TARGET highway_sim)
    message(FATAL_ERROR "MTHRL_PYTHON=ON needs the highway env (envs/highway in MTHRL_ONLY_PLUGINS)")
  endif()
  add_subdirectory(python)
endif()
if(MTHRL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MTHRL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MTHRL_FUZZ)
  enable_testing()  # fuzz/ registers bounded-time runs with ctest
  add_subdirectory(fuzz)
endif()
