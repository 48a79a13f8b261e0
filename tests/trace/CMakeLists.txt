# Episode traces: the JSON that `mthrl eval --record N` writes and `mthrl view` reads.
mthrl_add_test(trace_test SOURCES trace_recorder_test.cpp trace_reader_test.cpp)
