#include "sweep_progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "clock_text.hpp"

namespace mthrl::host {

SweepProgress::SweepProgress(std::size_t total, std::size_t complete, int slots)
    : terminal_(::isatty(STDERR_FILENO) == 1),
      total_(total),
      done_(complete),
      slots_(std::max(1, slots)) {
  show();
}

void SweepProgress::started() {
  ++running_;
  show();
}

void SweepProgress::done(double wall_s) {
  --running_;
  ++done_;
  ++timed_;
  wall_s_ += wall_s;
  show();
}

void SweepProgress::failed(const std::string& id, const std::string& error,
                           const std::string& log) {
  --running_;
  ++failed_;
  std::fprintf(stderr, "%ssweep: %s failed: %s (log: %s)\n", terminal_ ? "\r\033[K" : "",
               id.c_str(), error.c_str(), log.c_str());
  show();
}

void SweepProgress::stopped() {
  --running_;
  show();
}

void SweepProgress::close() const {
  if (terminal_) std::fprintf(stderr, "\n");
}

void SweepProgress::show() const {
  const std::size_t left = total_ - done_ - failed_;
  std::string eta = "--";
  if (timed_ > 0) {
    // The runs not finished share the slots; a running one is counted as half done.
    const double runs = static_cast<double>(left) - 0.5 * static_cast<double>(running_);
    eta = clock_text(wall_s_ / static_cast<double>(timed_) * runs / slots_);
  }
  const std::string line = fmt::format("sweep: {}/{} runs done, {} running, {} failed, ETA {}",
                                       done_, total_, running_, failed_, eta);
  if (terminal_) {
    std::fprintf(stderr, "\r%-78s", line.c_str());
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace mthrl::host
