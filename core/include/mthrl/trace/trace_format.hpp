#pragma once
// The version of the episode trace format (docs/traces.md) that TraceRecorder writes and
// read_trace() reads; a change of the format that old readers would misread raises it.

namespace mthrl::trace {

inline constexpr int kTraceVersion = 1;

}  // namespace mthrl::trace
