#include "mthrl/metrics/episode_summary.hpp"

#include <cmath>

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

namespace {

// The member of column m, for every column but kSteps (the one integer column): nullptr there.
template <class Summary>
auto* real_member(Summary& s, Metric m) {
  switch (m) {
    case Metric::kTR:
      return &s.tr;
    case Metric::kDS:
      return &s.ds;
    case Metric::kTLC:
      return &s.tlc;
    case Metric::kAS:
      return &s.as;
    case Metric::kAA:
      return &s.aa;
    case Metric::kCDD:
      return &s.cdd;
    case Metric::kCRStep:
      return &s.cr_step;
    case Metric::kCREpisode:
      return &s.cr_episode;
    case Metric::kTTCC:
      return &s.ttc_c;
    case Metric::kTTCT:
      return &s.ttc_t;
    case Metric::kTRTrain:
      return &s.tr_train;
    case Metric::kTimeS:
      return &s.time_s;
    case Metric::kKLow:
      return &s.k_low;
    case Metric::kHighCorrected:
      return &s.high_corrected;
    case Metric::kLowCorrected:
      return &s.low_corrected;
    case Metric::kSafetyStops:
      return &s.safety_stops;
    case Metric::kSteps:
      break;
  }
  return static_cast<decltype(&s.tr)>(nullptr);
}

}  // namespace

double EpisodeSummary::value(Metric m) const {
  if (m == Metric::kSteps) return static_cast<double>(steps);
  return *real_member(*this, m);
}

void EpisodeSummary::set(Metric m, double v) {
  if (m == Metric::kSteps) {
    steps = std::llround(v);
  } else {
    *real_member(*this, m) = v;
  }
}

}  // namespace mthrl::metrics
