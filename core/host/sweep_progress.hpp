#pragma once
// The live line of a whole sweep on stderr: runs done, running and failed, and the ETA from the
// mean wall time of the runs finished so far. On a terminal it is redrawn in place; elsewhere it
// is a plain line at every start and end of a run. A failed run always gets a line of its own
// with its error and log.

#include <cstddef>
#include <string>

namespace mthrl::host {

class SweepProgress {
 public:
  // `total` runs, of which `complete` were complete before this sweep started; `slots` run at once.
  SweepProgress(std::size_t total, std::size_t complete, int slots);

  void started();
  void done(double wall_s);
  void failed(const std::string& id, const std::string& error, const std::string& log);
  // A run stopped by a signal: neither done nor failed (the next sweep resumes it).
  void stopped();
  // Ends the live line.
  void close() const;

 private:
  void show() const;

  bool terminal_;
  std::size_t total_;
  std::size_t done_;
  std::size_t running_ = 0;
  std::size_t failed_ = 0;
  std::size_t timed_ = 0;  // runs finished by this sweep, whose wall time is known
  double wall_s_ = 0;
  int slots_;
};

}  // namespace mthrl::host
