#pragma once
// StepLog: every step of every test episode, written as steps.csv by `mthrl eval` (the data of
// the paper's Figs. 4-6: speed and acceleration, steering and CDD, TTC-C and TTC-T).
//
//   metrics::StepLog steps;
//   accumulator.set_step_sink([&](const metrics::StepSample& s) { steps.add(episode, s); });
//   ...
//   steps.write_csv(out_dir / "steps.csv");   // atomically
//
// steps.csv: a header line, then one line per step in the order added:
//   episode,step,time_s,speed,acceleration,steering,centre_offset,CDD,TTC_C,TTC_T,lane,
//   target_lane,collision,reward,K_h,K_l,high_corrected,low_corrected,safety_stop
// acceleration and steering are the executed commands, signed; centre_offset is signed and CDD is
// its absolute value; collision is 0 or 1; reward is the scoring reward. Numbers are printed in
// their shortest exact form, as in episodes.csv. The last five columns are the step's
// SafetyRecord (zero without a safety module). Rows are formatted as they arrive into one text
// buffer (about 150 bytes a step).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "mthrl/export.hpp"
#include "mthrl/metrics/episode_metrics.hpp"

namespace mthrl::metrics {

class MTHRL_API StepLog {
 public:
  StepLog();

  void add(std::int64_t episode, const StepSample& sample);
  std::int64_t rows() const { return rows_; }

  // The whole file, header included.
  std::string_view csv() const { return text_; }
  // Writes csv() to path with write_file_atomically(); throws std::runtime_error naming the path.
  void write_csv(const std::filesystem::path& path) const;

 private:
  std::string text_;
  std::int64_t rows_ = 0;
};

}  // namespace mthrl::metrics
