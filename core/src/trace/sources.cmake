# Episode traces: what `mthrl eval --record N` writes (docs/traces.md).
list(APPEND MTHRL_TRACE_SOURCES src/trace/trace_recorder.cpp)
