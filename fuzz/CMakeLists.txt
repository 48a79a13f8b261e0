# libFuzzer targets (opt-in: -DMTHRL_FUZZ=ON with clang; tools/run-fuzz.sh configures, builds and
# runs them for a bounded time). Each target compiles the code it fuzzes itself, so that the
# coverage instrumentation reaches it, and a ctest entry `fuzz.<target>` runs it for
# MTHRL_FUZZ_SECONDS over its committed corpus (copied, so that new inputs stay in the build tree).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MTHRL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(MTHRL_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz ctest entry runs")

set(sanitizers -fsanitize=fuzzer,address,undefined)
add_executable(highd_reader_fuzz highd_reader_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/core/src/highd/csv_cursor.cpp ${PROJECT_SOURCE_DIR}/core/src/highd/reader.cpp
  ${PROJECT_SOURCE_DIR}/core/src/highd/geometry.cpp)
target_include_directories(highd_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
target_compile_features(highd_reader_fuzz PRIVATE cxx_std_20)
target_compile_options(highd_reader_fuzz PRIVATE ${sanitizers} -g -O1)
target_link_options(highd_reader_fuzz PRIVATE ${sanitizers})
target_link_libraries(highd_reader_fuzz PRIVATE fmt::fmt)
set_target_properties(highd_reader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)

set(corpus ${PROJECT_BINARY_DIR}/fuzz/corpus/highd_reader)
add_test(NAME fuzz.highd_reader
         COMMAND sh -c "mkdir -p '${corpus}' && cp -n '${CMAKE_CURRENT_SOURCE_DIR}'/corpus/highd_reader/* '${corpus}'/ ; exec '$<TARGET_FILE:highd_reader_fuzz>' -max_total_time=${MTHRL_FUZZ_SECONDS} -timeout=10 '${corpus}'")
