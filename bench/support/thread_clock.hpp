#pragma once
// The benchmarks' own clock where Google Benchmark's does not fit (a peak measured next to a run,
// two batches compared inside one iteration).

#include <time.h>

namespace mthrl_bench {

// CPU time of the calling thread [s]: single-threaded it equals wall time on an idle machine,
// and it does not count the time other processes take the core away.
inline double thread_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace mthrl_bench
