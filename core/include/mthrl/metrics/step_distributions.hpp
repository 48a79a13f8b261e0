#pragma once
// StepDistributions: the distributions of the test steps that the paper's Figs. 4-6 draw, as
// counts on fixed bins, written as distributions.csv by `mthrl eval` beside steps.csv:
//   Fig. 4  speed x acceleration  40 x 40 bins over [0, 40) m/s x [-3, 3) m/s^2
//   Fig. 5  CDD x steering        40 x 40 bins over [0, 2) m x [-0.3, 0.3) rad
//   Fig. 6  TTC-C and TTC-T       bins of 0.01 s over [0, 10), and one bin at the 10 s cap
// and, for the checks that a policy drives rather than games its reward (slow crawling, spinning,
// driving across the road), the heading relative to the lane: bins of 1 degree over [-90, 90).
// Values outside a histogram's range count in its edge bins. Counts add up, so the
// distributions of a method's runs pool exactly (merge()); a run's file is a few kilobytes where
// its steps.csv is megabytes, so a results directory can keep it.
//
//   metrics::StepDistributions d;
//   accumulator.set_step_sink([&](const metrics::StepSample& s) { d.add(s); });
//   d.write_csv(out_dir / "distributions.csv");   // atomically
//
//   metrics::StepDistributions pooled;
//   for (const auto& run : runs) pooled.merge(metrics::StepDistributions::read_csv(run / ...));
//   pooled.percent(Joint::kAccelerationSpeed, i, j);  pooled.box(Ttc::kTarget).median;
//
// distributions.csv: the header "figure,x_bin,y_bin,count", then one row per non-empty bin:
// figure 4 or 5 with the bin of the first and of the second quantity above; figure 6 with
// x_bin 0 (TTC-C) or 1 (TTC-T) and y_bin the TTC bin (1000: at the cap); "figure" 0 (no figure
// of the paper) with x_bin 0 and y_bin the heading's bin (0: -90 degrees or less).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/metrics/episode_metrics.hpp"

namespace mthrl::metrics {

// A quantity's bins: `bins` equal bins over [lo, hi); values outside go to the edge bins.
struct BinnedAxis {
  const char* column;  // the steps.csv column
  double lo, hi;
  int bins;

  int bin(double value) const;
  double centre(int bin) const { return lo + (bin + 0.5) * (hi - lo) / bins; }
};

// The boxplot of one TTC (Fig. 6): quartiles, and whiskers at the most extreme values within
// 1.5 interquartile ranges of the box (the convention of gnuplot's and matplotlib's boxplots).
// Each value is its bin's representative (the centre, or 10 s at the cap), so within 0.005 s.
struct TtcBox {
  double whisker_low, q1, median, q3, whisker_high;
};

class MTHRL_API StepDistributions {
 public:
  enum class Joint { kAccelerationSpeed, kSteeringCdd };  // Figs. 4 and 5
  enum class Ttc { kCurrent, kTarget };                   // Fig. 6

  static constexpr int kJointBins = 40;
  static constexpr int kTtcBins = 1000;  // of 0.01 s below the cap; bin kTtcBins is the cap
  static constexpr double kTtcCap = 10.0;
  static constexpr int kHeadingBins = 180;  // of 1 degree over [-90, 90)
  // The axes of a joint histogram: x first, then y (speed, acceleration; CDD, steering).
  static std::array<BinnedAxis, 2> axes(Joint joint);

  void add(const StepSample& sample);
  void merge(const StepDistributions& other);

  std::int64_t steps() const { return steps_; }
  // The share of the steps in bin (x, y) of a joint histogram, in percent (0 without steps).
  double percent(Joint joint, int x, int y) const;
  // Fig. 6's box of a TTC; std::logic_error without steps.
  TtcBox box(Ttc which) const;
  // The box of the steps with a TTC below the cap, those where a neighbour closes in: where
  // most steps sit at the cap, box() collapses onto it and this one still tells methods apart.
  // None without such steps.
  std::optional<TtcBox> box_below_cap(Ttc which) const;
  // The share of the steps with a TTC below the cap, in percent (0 without steps).
  double percent_below_cap(Ttc which) const;
  // The share of the steps slower than `speed` [m/s] in percent, counting the 1 m/s speed bins
  // wholly below it (exact for whole numbers).
  double percent_slower_than(double speed) const;
  // The q-quantile (0-1) of |heading| [degrees], to the upper edge of its 1-degree bin; the
  // largest is max_abs_heading_deg(). 90 means 90 degrees or more. 0 without steps.
  double abs_heading_quantile_deg(double q) const;
  double max_abs_heading_deg() const { return abs_heading_quantile_deg(1.0); }

  // Writes distributions.csv with write_file_atomically(); throws std::runtime_error naming it.
  void write_csv(const std::filesystem::path& path) const;
  // Reads one; throws std::runtime_error "<path>:<line>: ..." for a malformed row, a bin out of
  // range, or figures whose step counts disagree.
  static StepDistributions read_csv(const std::filesystem::path& path);

 private:
  std::int64_t& joint_count(Joint joint, int x, int y);
  std::int64_t& ttc_count(Ttc which, int bin);
  // Counts per bin of |heading|: bin k holds [k, k + 1) degrees.
  std::vector<std::int64_t> abs_heading_counts() const;

  std::array<std::vector<std::int64_t>, 2> joint_{
      std::vector<std::int64_t>(kJointBins * kJointBins),
      std::vector<std::int64_t>(kJointBins* kJointBins)};
  std::array<std::vector<std::int64_t>, 2> ttc_{std::vector<std::int64_t>(kTtcBins + 1),
                                                std::vector<std::int64_t>(kTtcBins + 1)};
  std::vector<std::int64_t> heading_ = std::vector<std::int64_t>(kHeadingBins);
  std::int64_t steps_ = 0;
};

}  // namespace mthrl::metrics
