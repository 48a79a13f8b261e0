# The highD recording format of the core (read, validate, derive, write, lane conventions), and
# the round trip highway -> export-highd -> highd replay, which needs both env plugins' internals.
mthrl_add_test(highd_format_test SOURCES format_test.cpp)
if(TARGET highway_sim AND TARGET highd_replay)
  mthrl_add_test(highd_round_trip_test SOURCES round_trip_test.cpp
                 LIBS highway_sim highd_replay CLI11::CLI11)
endif()
