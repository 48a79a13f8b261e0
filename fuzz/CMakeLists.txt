# libFuzzer targets (opt-in: -DMTHRL_FUZZ=ON with clang; tools/run-fuzz.sh configures, builds and
# runs them for a bounded time). Each target compiles the code it fuzzes itself, so that the
# coverage instrumentation reaches it, and a ctest entry `fuzz.<target>` runs it for
# MTHRL_FUZZ_SECONDS over its committed corpus (copied, so that new inputs stay in the build tree).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MTHRL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(MTHRL_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz ctest entry runs")

set(sanitizers -fsanitize=fuzzer,address,undefined)

# mthrl_add_fuzz_target(NAME SOURCES src...): the target NAME_fuzz from NAME_fuzz.cpp and the
# sources it fuzzes, and its ctest entry fuzz.NAME over fuzz/corpus/NAME/.
function(mthrl_add_fuzz_target NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  set(target ${NAME}_fuzz)
  add_executable(${target} ${target}.cpp ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
  target_compile_features(${target} PRIVATE cxx_std_20)
  target_compile_options(${target} PRIVATE ${sanitizers} -g -O1)
  target_link_options(${target} PRIVATE ${sanitizers})
  target_link_libraries(${target} PRIVATE fmt::fmt)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set(corpus ${PROJECT_BINARY_DIR}/fuzz/corpus/${NAME})
  add_test(NAME fuzz.${NAME}
           COMMAND sh -c "mkdir -p '${corpus}' && cp -n '${CMAKE_CURRENT_SOURCE_DIR}'/corpus/${NAME}/* '${corpus}'/ ; exec '$<TARGET_FILE:${target}>' -max_total_time=${MTHRL_FUZZ_SECONDS} -timeout=10 '${corpus}'")
endfunction()

set(core ${PROJECT_SOURCE_DIR}/core/src)
mthrl_add_fuzz_target(highd_reader
  SOURCES ${core}/highd/csv_cursor.cpp ${core}/highd/reader.cpp ${core}/highd/geometry.cpp)
mthrl_add_fuzz_target(trace_reader
  SOURCES ${core}/io/json.cpp ${core}/io/read_file.cpp ${core}/trace/trace_reader.cpp)
mthrl_add_fuzz_target(config_loader
  SOURCES ${core}/config/yaml_tree.cpp ${core}/config/error.cpp ${core}/config/source.cpp)
target_link_libraries(config_loader_fuzz PRIVATE yaml-cpp)
mthrl_add_fuzz_target(checkpoint_reader
  SOURCES ${core}/runner/checkpoint_file.cpp ${core}/rl/state_io.cpp ${core}/nn/archive.cpp
          ${core}/io/atomic_file.cpp ${core}/rl/rng.cpp)
target_link_libraries(checkpoint_reader_fuzz PRIVATE Eigen3::Eigen Boost::headers)
set(highway ${PROJECT_SOURCE_DIR}/plugins/envs/highway)
mthrl_add_fuzz_target(init_csv_reader
  SOURCES ${highway}/init_csv.cpp ${highway}/csv_table.cpp ${highway}/road.cpp
          ${core}/io/read_file.cpp ${core}/driving/math.cpp)
target_include_directories(init_csv_reader_fuzz PRIVATE ${highway})
