# Shared build rules for the core, the host, every plugin, test and benchmark.
#
# mthrl_flags carries everything that must be identical across the host and the plugins: the
# language level, symbol visibility, the target CPU and Eigen's alignment. A plugin compiled with a
# different -march or EIGEN_MAX_ALIGN_BYTES would pass Eigen objects with another layout, which the
# plugin handshake detects; using this one target keeps it from happening in the first place.

add_library(mthrl_flags INTERFACE)
target_compile_features(mthrl_flags INTERFACE cxx_std_20)
target_compile_options(mthrl_flags INTERFACE -Wall -Wextra -fvisibility=hidden
                                             -fvisibility-inlines-hidden)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2 and
# above (GCC bugs 105329, 105651); it fires from inlined std::string code, not from ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mthrl_flags INTERFACE -Wno-restrict)
endif()
if(MTHRL_NATIVE)
  target_compile_options(mthrl_flags INTERFACE -march=native)
endif()
if(MTHRL_PORTABLE_NUMERICS)
  target_compile_options(mthrl_flags INTERFACE -ffp-contract=off)
endif()
# One alignment for everyone, whatever -march enables (AVX would otherwise raise it to 32).
target_compile_definitions(mthrl_flags INTERFACE EIGEN_MAX_ALIGN_BYTES=32 BOOST_DLL_USE_STD_FS)
set_target_properties(mthrl_flags PROPERTIES INTERFACE_POSITION_INDEPENDENT_CODE ON)

# The hash of the SDK's public headers, which every plugin's handshake carries (plugin.hpp): a
# generated source defining mthrl::detail::kSdkHeadersHash, regenerated whenever a header changes,
# and compiled into every binary that links mthrl_flags (each keeps a hidden copy of its own).
file(GLOB_RECURSE mthrl_sdk_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/include/mthrl/*.hpp)
set(mthrl_sdk_hash_source ${PROJECT_BINARY_DIR}/generated/sdk_headers_hash.cpp)
add_custom_command(
  OUTPUT ${mthrl_sdk_hash_source}
  COMMAND ${CMAKE_COMMAND} -DHEADERS_DIR=${PROJECT_SOURCE_DIR}/core/include/mthrl
          -DOUTPUT=${mthrl_sdk_hash_source} -P ${PROJECT_SOURCE_DIR}/cmake/sdk_headers_hash.cmake
  DEPENDS ${mthrl_sdk_headers} ${PROJECT_SOURCE_DIR}/cmake/sdk_headers_hash.cmake
  COMMENT "Hashing the SDK's public headers")
add_library(mthrl_sdk_hash OBJECT ${mthrl_sdk_hash_source})
target_compile_features(mthrl_sdk_hash PRIVATE cxx_std_20)
target_compile_options(mthrl_sdk_hash PRIVATE -fvisibility=hidden)
set_target_properties(mthrl_sdk_hash PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(mthrl_flags INTERFACE $<TARGET_OBJECTS:mthrl_sdk_hash>)

# mthrl_add_plugin(NAME KIND SOURCES src... [TESTS test_src...] [LIBS lib...])
#
# Builds lib/mthrl/plugins/mthrl_<kind>_<name>.so as a MODULE that links only libmthrl_core (plus
# LIBS), and, when TESTS are given, a GoogleTest executable <name>_test that compiles the plugin's
# sources directly so its internals can be unit-tested.
function(mthrl_add_plugin NAME)
  cmake_parse_arguments(ARG "" "KIND" "SOURCES;TESTS;LIBS" ${ARGN})
  if(NOT ARG_KIND)
    message(FATAL_ERROR "mthrl_add_plugin(${NAME}): KIND is required")
  endif()
  set(target mthrl_${ARG_KIND}_${NAME})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE mthrl::core ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${target}
                        LIBRARY_OUTPUT_DIRECTORY ${MTHRL_PLUGIN_OUTPUT_DIRECTORY}
                        BUILD_RPATH "$ORIGIN/../.." INSTALL_RPATH "$ORIGIN/../..")
  add_dependencies(mthrl_plugins ${target})
  if(ARG_TESTS AND MTHRL_BUILD_TESTS)
    set(lib_sources ${ARG_SOURCES})
    mthrl_add_test(${NAME}_test SOURCES ${ARG_TESTS} ${lib_sources} LIBS ${ARG_LIBS})
  endif()
endfunction()

# mthrl_add_test(NAME SOURCES src... [LIBS lib...] [PLUGINS plugin_target...])
#
# A GoogleTest executable registered with ctest through gtest_discover_tests. PLUGINS are the
# plugins it loads at run time: it depends on them, and is skipped when MTHRL_ONLY_PLUGINS leaves
# one of them out. Tests run from the
# source tree root so that relative fixture paths (tests/fixtures/...) resolve the same way
# for every suite; MTHRL_SOURCE_DIR and MTHRL_BINARY_DIR are passed in as definitions, and
# tests/ is on the include path for the shared helpers ("support/policy_testing.hpp", ...).
function(mthrl_add_test NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PLUGINS" ${ARGN})
  mthrl_plugins_defined(plugins_defined ${ARG_PLUGINS})
  if(NOT plugins_defined)
    return()
  endif()
  add_executable(${NAME} ${ARG_SOURCES})
  if(ARG_PLUGINS)
    add_dependencies(${NAME} ${ARG_PLUGINS})
  endif()
  target_link_libraries(${NAME} PRIVATE mthrl::core mthrl::testing GTest::gtest GTest::gtest_main
                                        ${ARG_LIBS})
  target_include_directories(${NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${NAME} PRIVATE MTHRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MTHRL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # Test names start with the executable's ("highway_test.Highway...") so that
  # `ctest -R highway` selects an area by the name of its suite binary.
  gtest_discover_tests(${NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       TEST_PREFIX "${NAME}.")
endfunction()

# TRUE in OUT when every plugin target named after it is defined (MTHRL_ONLY_PLUGINS may leave
# some out).
function(mthrl_plugins_defined OUT)
  set(${OUT} TRUE PARENT_SCOPE)
  foreach(plugin IN LISTS ARGN)
    if(NOT TARGET ${plugin})
      set(${OUT} FALSE PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

# mthrl_add_bench(NAME SOURCES src... [LIBS lib...] [PLUGINS plugin_target...]): a Google
# Benchmark program in bench/, with bench/ on its include path ("support/thread_clock.hpp");
# PLUGINS as for mthrl_add_test, plus MTHRL_PLUGIN_DIR defined to where they are built.
function(mthrl_add_bench NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PLUGINS" ${ARGN})
  mthrl_plugins_defined(plugins_defined ${ARG_PLUGINS})
  if(NOT plugins_defined)
    return()
  endif()
  add_executable(${NAME} ${ARG_SOURCES})
  target_include_directories(${NAME} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  if(ARG_PLUGINS)
    add_dependencies(${NAME} ${ARG_PLUGINS})
    target_compile_definitions(${NAME} PRIVATE MTHRL_PLUGIN_DIR="${MTHRL_PLUGIN_OUTPUT_DIRECTORY}")
  endif()
  target_link_libraries(${NAME} PRIVATE mthrl::core mthrl::testing benchmark::benchmark ${ARG_LIBS})
  target_compile_definitions(${NAME} PRIVATE MTHRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

# Every plugin is a dependency of this target, so building `mthrl` builds them all.
add_custom_target(mthrl_plugins)

# Adds every immediate sub-folder of the current source directory that has a CMakeLists.txt, so
# a new area of tests or benchmarks needs no edit of its parent.
function(mthrl_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(dir IN LISTS children)
    if(EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
