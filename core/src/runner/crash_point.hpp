#pragma once
// A test hook for the crash tests of `mthrl train --resume` (tests/cli/resume_test.cpp): with the
// environment variable MTHRL_TEST_CRASH=<point>, the process kills itself with SIGKILL on
// reaching that point, as a power cut or the OOM killer would. The points are
//   episode:<n>      after episode n's row of progress.csv, before anything else of it is written
//   checkpoint:<n>   halfway through writing the temporary file of ckpt-<n>.state
//   best-model:<n>   in the swap of model-best/ after validation n: the old one removed, the new
//                    one not yet in its place
// and one more, which sends SIGTERM instead (the handler of `mthrl train` then stops the run):
//   sigterm:<n>      after episode n's row of progress.csv
// Without the variable (always, outside the tests) it costs one getenv per call.

#include <string_view>

namespace mthrl::runner {

// True when MTHRL_TEST_CRASH names `point`.
bool crash_requested(std::string_view point);
// SIGKILL to this process.
[[noreturn]] void crash_now();

}  // namespace mthrl::runner
