#pragma once
// One `mthrl train` at a time per run directory: two resumes of one run (a sweep started twice,
// or a hand-typed --resume beside a sweep) would interleave their checkpoints and logs. The lock
// is an flock() on RUN_DIR/train.lock, so it goes with the process however it ends, SIGKILL
// included; the file stays, holding the last holder's pid.

#include <filesystem>

namespace mthrl::host {

class RunLock {
 public:
  // Takes the lock of `run_dir` (which must exist), or throws std::invalid_argument naming the
  // directory and the pid that holds it.
  explicit RunLock(const std::filesystem::path& run_dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace mthrl::host
