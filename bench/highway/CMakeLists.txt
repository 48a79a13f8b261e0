# The highway simulator's throughput: highway-env's fast-v0 and v0 set-ups, the paper scenario,
# and scaling with the number of vehicles (against the quadratic highway-env-style loops).
if(TARGET highway_sim)
  mthrl_add_bench(highway_bench SOURCES highway_bench.cpp LIBS highway_sim)
endif()
