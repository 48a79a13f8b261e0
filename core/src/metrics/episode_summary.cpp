#include "mthrl/metrics/episode_summary.hpp"

namespace mthrl::metrics {

std::string_view csv_name(Metric m) {
  switch (m) {
    case Metric::kTR:
      return "TR";
    case Metric::kDS:
      return "DS";
    case Metric::kTLC:
      return "TLC";
    case Metric::kAS:
      return "AS";
    case Metric::kAA:
      return "AA";
    case Metric::kCDD:
      return "CDD";
    case Metric::kCRStep:
      return "CR_step";
    case Metric::kCREpisode:
      return "CR_episode";
    case Metric::kTTCC:
      return "TTC_C";
    case Metric::kTTCT:
      return "TTC_T";
    case Metric::kTRTrain:
      return "TR_train";
    case Metric::kSteps:
      return "steps";
    case Metric::kTimeS:
      return "time_s";
    case Metric::kKLow:
      return "K_l";
    case Metric::kHighCorrected:
      return "high_corrected";
    case Metric::kLowCorrected:
      return "low_corrected";
    case Metric::kSafetyStops:
      return "safety_stops";
  }
  return "?";
}

double EpisodeSummary::value(Metric m) const {
  switch (m) {
    case Metric::kTR:
      return tr;
    case Metric::kDS:
      return ds;
    case Metric::kTLC:
      return tlc;
    case Metric::kAS:
      return as;
    case Metric::kAA:
      return aa;
    case Metric::kCDD:
      return cdd;
    case Metric::kCRStep:
      return cr_step;
    case Metric::kCREpisode:
      return cr_episode;
    case Metric::kTTCC:
      return ttc_c;
    case Metric::kTTCT:
      return ttc_t;
    case Metric::kTRTrain:
      return tr_train;
    case Metric::kSteps:
      return static_cast<double>(steps);
    case Metric::kTimeS:
      return time_s;
    case Metric::kKLow:
      return k_low;
    case Metric::kHighCorrected:
      return high_corrected;
    case Metric::kLowCorrected:
      return low_corrected;
    case Metric::kSafetyStops:
      return safety_stops;
  }
  return 0;
}

}  // namespace mthrl::metrics
