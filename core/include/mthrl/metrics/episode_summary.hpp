#pragma once
// EpisodeSummary: the metrics of one episode, the paper's Table II columns (Sec. V-A "Evaluation
// Metrics") plus what the runner logs with them. EpisodeMetrics (episode_metrics.hpp) fills one;
// docs/metrics.md gives each definition and the reading of the paper behind it.
//
//   const metrics::EpisodeSummary s = accumulator.finish();
//   for (metrics::Metric m : metrics::kEpisodeColumns) row += fmt::format(",{}", s.value(m));
//
// Column names (every CSV uses them, in this order):
//   TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_C,TTC_T,TR_train,steps,time_s,
//   K_l,high_corrected,low_corrected,safety_stops
// The last four say what the safety module did (zero without one).

#include <array>
#include <cstdint>
#include <string_view>

#include "mthrl/export.hpp"

namespace mthrl::metrics {

// One column of an EpisodeSummary. The order is the CSV order above.
enum class Metric {
  kTR,             // T_l x sum of the scoring reward (Eq. 20 without the K terms)
  kDS,             // mean ego speed [m/s]
  kTLC,            // lane changes in the episode
  kAS,             // mean |steering| [rad]
  kAA,             // mean |acceleration| [m/s^2]
  kCDD,            // mean |offset from the current lane's centreline| [m]
  kCRStep,         // collisions / steps
  kCREpisode,      // 1 if the episode had a collision, else 0
  kTTCC,           // mean TTC to the leader in the current lane, capped [s]
  kTTCT,           // mean TTC to the leader in the target lane, capped [s]
  kTRTrain,        // T_l x sum of the training reward (Eq. 20 with the K terms)
  kSteps,          // low-level steps
  kTimeS,          // simulated time: sum of T_l [s]
  kKLow,           // mean risk severity K^l after each step (Eq. 21)
  kHighCorrected,  // share of steps driven on a guidance the high correction chose (Eq. 8)
  kLowCorrected,   // share of steps whose action the low correction replaced (Eq. 10)
  kSafetyStops,    // segments ended by the safety-aware termination C (Eq. 12)
};

inline constexpr int kMetricCount = 17;

// Every column in CSV order.
inline constexpr std::array<Metric, kMetricCount> kEpisodeColumns = {
    Metric::kTR,         Metric::kDS,   Metric::kTLC,           Metric::kAS,
    Metric::kAA,         Metric::kCDD,  Metric::kCRStep,        Metric::kCREpisode,
    Metric::kTTCC,       Metric::kTTCT, Metric::kTRTrain,       Metric::kSteps,
    Metric::kTimeS,      Metric::kKLow, Metric::kHighCorrected, Metric::kLowCorrected,
    Metric::kSafetyStops};

// The CSV name of a column ("TR", "CR_step", "TTC_C", ...).
MTHRL_API std::string_view csv_name(Metric m);

struct EpisodeSummary {
  double tr = 0;
  double ds = 0;
  double tlc = 0;
  double as = 0;
  double aa = 0;
  double cdd = 0;
  double cr_step = 0;
  double cr_episode = 0;
  double ttc_c = 0;
  double ttc_t = 0;
  double tr_train = 0;
  std::int64_t steps = 0;
  double time_s = 0;
  double k_low = 0;
  double high_corrected = 0;
  double low_corrected = 0;
  double safety_stops = 0;

  // The column `m` as a double (steps converted).
  MTHRL_API double value(Metric m) const;
  // Sets the column `m` (steps rounded to the nearest integer), the inverse of value().
  MTHRL_API void set(Metric m, double v);
  // A sum over the episode per 100 s of its driving (0 for an episode of no time): compares the
  // sums of episodes of other lengths (highD replay's 15-30 s with the highway env's 100 s).
  double per_100s(double sum) const { return time_s > 0 ? sum * 100 / time_s : 0; }
  // Collisions in the episode (CR_step x steps, a count).
  double collisions() const { return cr_step * static_cast<double>(steps); }
};

}  // namespace mthrl::metrics
