# highD replay: loading a 17-minute recording (against reading its bytes) and control steps per
# second (against the highway env's paper scenario), on a synthetic recording of export-highd.
if(TARGET highd_replay AND TARGET highway_sim)
  mthrl_add_bench(highd_bench SOURCES highd_bench.cpp LIBS highd_replay highway_sim CLI11::CLI11)
endif()
