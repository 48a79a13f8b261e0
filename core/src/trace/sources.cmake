# Episode traces: what `mthrl eval --record N` writes and `mthrl view` reads (docs/traces.md).
list(APPEND MTHRL_TRACE_SOURCES src/trace/trace_recorder.cpp src/trace/trace_reader.cpp)
