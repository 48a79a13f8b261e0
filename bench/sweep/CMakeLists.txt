# Runs the host binary: `mthrl sweep` with 1 and with 2 workers.
mthrl_add_bench(sweep_bench SOURCES sweep_bench.cpp)
if(TARGET sweep_bench)
  add_dependencies(sweep_bench mthrl)
  target_compile_definitions(sweep_bench PRIVATE MTHRL_HOST="$<TARGET_FILE:mthrl>")
endif()
