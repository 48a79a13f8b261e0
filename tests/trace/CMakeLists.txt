# Episode traces: the JSON that `mthrl eval --record N` writes.
mthrl_add_test(trace_test SOURCES trace_recorder_test.cpp)
