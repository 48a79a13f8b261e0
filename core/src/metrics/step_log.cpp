#include "mthrl/metrics/step_log.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "mthrl/io/atomic_file.hpp"

namespace mthrl::metrics {

StepLog::StepLog()
    : text_(
          "episode,step,time_s,speed,acceleration,steering,centre_offset,CDD,TTC_C,TTC_T,lane,"
          "target_lane,collision,reward,K_h,K_l,high_corrected,low_corrected,safety_stop\n") {}

void StepLog::add(std::int64_t episode, const StepSample& s) {
  // fmt's "{}" prints a double in its shortest exact form, like detail::exact().
  const SafetyRecord& k = s.safety;
  fmt::format_to(std::back_inserter(text_),
                 "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", episode, s.step,
                 s.time_s, s.speed, s.acceleration, s.steering, s.centre_offset,
                 std::abs(s.centre_offset), s.ttc_current, s.ttc_target, s.lane, s.target_lane,
                 s.collision ? 1 : 0, s.scoring_reward, k.risk_high, k.risk_low,
                 k.high_corrected ? 1 : 0, k.low_corrected ? 1 : 0, k.stop ? 1 : 0);
  ++rows_;
}

void StepLog::write_csv(const std::filesystem::path& path) const {
  write_file_atomically(path, text_);
}

}  // namespace mthrl::metrics
