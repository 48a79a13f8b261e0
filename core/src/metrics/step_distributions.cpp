#include "mthrl/metrics/step_distributions.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/io/csv_columns.hpp"

namespace mthrl::metrics {
namespace {

constexpr BinnedAxis kSpeed{"speed", 0, 40, StepDistributions::kJointBins};
constexpr BinnedAxis kAcceleration{"acceleration", -3, 3, StepDistributions::kJointBins};
constexpr BinnedAxis kCdd{"CDD", 0, 2, StepDistributions::kJointBins};
constexpr BinnedAxis kSteering{"steering", -0.3, 0.3, StepDistributions::kJointBins};

// The file's figure numbers, the paper's.
constexpr int kFigure[] = {4, 5};
constexpr int kTtcFigure = 6;
constexpr int kHeadingFigure = 0;  // no figure of the paper

constexpr double kDegree = 3.14159265358979323846 / 180;
constexpr BinnedAxis kHeading{"heading", -90 * kDegree, 90 * kDegree,
                              StepDistributions::kHeadingBins};

int ttc_bin(double ttc) {
  if (!(ttc < StepDistributions::kTtcCap)) return StepDistributions::kTtcBins;  // the cap, NaN
  return std::clamp(
      static_cast<int>(ttc / StepDistributions::kTtcCap * StepDistributions::kTtcBins), 0,
      StepDistributions::kTtcBins - 1);
}

double ttc_value(int bin) {
  constexpr double width = StepDistributions::kTtcCap / StepDistributions::kTtcBins;
  return bin == StepDistributions::kTtcBins ? StepDistributions::kTtcCap : (bin + 0.5) * width;
}

// The representative value of the bin that holds the k-th smallest (0-based) of the counts.
int bin_of_rank(std::span<const std::int64_t> counts, std::int64_t k) {
  std::int64_t seen = 0;
  for (std::size_t b = 0; b < counts.size(); ++b) {
    seen += counts[b];
    if (seen > k) return static_cast<int>(b);
  }
  return static_cast<int>(counts.size()) - 1;
}

// The box of the `n` TTCs counted on `counts`, the first of the TTC bins.
TtcBox box_of(std::span<const std::int64_t> counts, std::int64_t n) {
  const auto quantile = [&](double p) {
    return ttc_value(bin_of_rank(counts, static_cast<std::int64_t>(p * (n - 1) + 0.5)));
  };
  TtcBox box{.whisker_low = 0,
             .q1 = quantile(0.25),
             .median = quantile(0.5),
             .q3 = quantile(0.75),
             .whisker_high = 0};
  const double reach = 1.5 * (box.q3 - box.q1);
  box.whisker_low = box.q1;
  box.whisker_high = box.q3;
  for (std::size_t b = 0; b < counts.size(); ++b) {
    if (counts[b] == 0) continue;
    const double v = ttc_value(static_cast<int>(b));
    if (v >= box.q1 - reach) box.whisker_low = std::min(box.whisker_low, v);
    if (v <= box.q3 + reach) box.whisker_high = std::max(box.whisker_high, v);
  }
  return box;
}

std::int64_t whole(double value, const std::filesystem::path& path, std::size_t row,
                   const char* column) {
  if (!(value >= 0) || value != std::floor(value) || value > 9.0e15) {
    throw std::runtime_error(fmt::format("{}:{}: {} must be a whole number >= 0, got {}",
                                         path.string(), row + 2, column, value));
  }
  return static_cast<std::int64_t>(value);
}

}  // namespace

int BinnedAxis::bin(double value) const {
  const double b = std::floor((value - lo) / (hi - lo) * bins);
  if (!(b >= 0)) return 0;  // below, or NaN
  return b >= bins ? bins - 1 : static_cast<int>(b);
}

std::array<BinnedAxis, 2> StepDistributions::axes(Joint joint) {
  return joint == Joint::kAccelerationSpeed ? std::array{kSpeed, kAcceleration}
                                            : std::array{kCdd, kSteering};
}

std::int64_t& StepDistributions::joint_count(Joint joint, int x, int y) {
  return joint_[static_cast<std::size_t>(joint)][static_cast<std::size_t>(x * kJointBins + y)];
}

std::int64_t& StepDistributions::ttc_count(Ttc which, int bin) {
  return ttc_[static_cast<std::size_t>(which)][static_cast<std::size_t>(bin)];
}

void StepDistributions::add(const StepSample& s) {
  const double cdd = std::abs(s.centre_offset);
  ++joint_count(Joint::kAccelerationSpeed, kSpeed.bin(s.speed), kAcceleration.bin(s.acceleration));
  ++joint_count(Joint::kSteeringCdd, kCdd.bin(cdd), kSteering.bin(s.steering));
  ++ttc_count(Ttc::kCurrent, ttc_bin(s.ttc_current));
  ++ttc_count(Ttc::kTarget, ttc_bin(s.ttc_target));
  ++heading_[static_cast<std::size_t>(kHeading.bin(s.heading))];
  ++steps_;
}

void StepDistributions::merge(const StepDistributions& other) {
  for (std::size_t f = 0; f < 2; ++f) {
    std::transform(joint_[f].begin(), joint_[f].end(), other.joint_[f].begin(), joint_[f].begin(),
                   std::plus<>());
    std::transform(ttc_[f].begin(), ttc_[f].end(), other.ttc_[f].begin(), ttc_[f].begin(),
                   std::plus<>());
  }
  std::transform(heading_.begin(), heading_.end(), other.heading_.begin(), heading_.begin(),
                 std::plus<>());
  steps_ += other.steps_;
}

double StepDistributions::percent_slower_than(double speed) const {
  if (steps_ == 0) return 0;
  std::int64_t n = 0;
  const std::vector<std::int64_t>& joint =
      joint_[static_cast<std::size_t>(Joint::kAccelerationSpeed)];
  for (int x = 0;
       x < kJointBins && kSpeed.lo + (x + 1) * (kSpeed.hi - kSpeed.lo) / kJointBins <= speed; ++x) {
    for (int y = 0; y < kJointBins; ++y) n += joint[static_cast<std::size_t>(x * kJointBins + y)];
  }
  return 100.0 * static_cast<double>(n) / static_cast<double>(steps_);
}

std::vector<std::int64_t> StepDistributions::abs_heading_counts() const {
  // Bin b of heading_ holds [b - 90, b - 89) degrees, so |heading| of bins 90 + k and 89 - k
  // lies in [k, k + 1).
  std::vector<std::int64_t> counts(kHeadingBins / 2);
  for (int k = 0; k < kHeadingBins / 2; ++k) {
    counts[static_cast<std::size_t>(k)] =
        heading_[static_cast<std::size_t>(kHeadingBins / 2 + k)] +
        heading_[static_cast<std::size_t>(kHeadingBins / 2 - 1 - k)];
  }
  return counts;
}

double StepDistributions::abs_heading_quantile_deg(double q) const {
  if (steps_ == 0) return 0;
  const std::int64_t rank = static_cast<std::int64_t>(q * static_cast<double>(steps_ - 1) + 0.5);
  return bin_of_rank(abs_heading_counts(), rank) + 1.0;
}

double StepDistributions::percent(Joint joint, int x, int y) const {
  if (steps_ == 0) return 0;
  const std::int64_t n =
      joint_[static_cast<std::size_t>(joint)][static_cast<std::size_t>(x * kJointBins + y)];
  return 100.0 * static_cast<double>(n) / static_cast<double>(steps_);
}

TtcBox StepDistributions::box(Ttc which) const {
  if (steps_ == 0) throw std::logic_error("StepDistributions::box: no steps");
  return box_of(ttc_[static_cast<std::size_t>(which)], steps_);
}

std::optional<TtcBox> StepDistributions::box_below_cap(Ttc which) const {
  const std::vector<std::int64_t>& counts = ttc_[static_cast<std::size_t>(which)];
  const std::int64_t below = steps_ - counts.back();
  if (below == 0) return std::nullopt;
  return box_of(std::span(counts).first(kTtcBins), below);  // every bin but the cap's
}

double StepDistributions::percent_below_cap(Ttc which) const {
  if (steps_ == 0) return 0;
  const std::int64_t at_cap = ttc_[static_cast<std::size_t>(which)].back();
  return 100.0 * static_cast<double>(steps_ - at_cap) / static_cast<double>(steps_);
}

void StepDistributions::write_csv(const std::filesystem::path& path) const {
  std::string text = "figure,x_bin,y_bin,count\n";
  for (std::size_t f = 0; f < 2; ++f) {
    for (int x = 0; x < kJointBins; ++x) {
      for (int y = 0; y < kJointBins; ++y) {
        const std::int64_t n = joint_[f][static_cast<std::size_t>(x * kJointBins + y)];
        if (n > 0) text += fmt::format("{},{},{},{}\n", kFigure[f], x, y, n);
      }
    }
  }
  for (std::size_t which = 0; which < 2; ++which) {
    for (int b = 0; b <= kTtcBins; ++b) {
      const std::int64_t n = ttc_[which][static_cast<std::size_t>(b)];
      if (n > 0) text += fmt::format("{},{},{},{}\n", kTtcFigure, which, b, n);
    }
  }
  for (int b = 0; b < kHeadingBins; ++b) {
    const std::int64_t n = heading_[static_cast<std::size_t>(b)];
    if (n > 0) text += fmt::format("{},0,{},{}\n", kHeadingFigure, b, n);
  }
  try {
    write_file_atomically(path, text);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), e.what()));
  }
}

StepDistributions StepDistributions::read_csv(const std::filesystem::path& path) {
  const io::CsvColumns c = io::read_csv_columns(path, {"figure", "x_bin", "y_bin", "count"},
                                                io::EmptyField::kError, std::size_t{16} << 20);
  StepDistributions d;
  std::array<std::int64_t, 5> totals{};  // Fig. 4, Fig. 5, TTC-C, TTC-T, heading
  for (std::size_t r = 0; r < c.rows(); ++r) {
    const std::int64_t figure = whole(c.at("figure")[r], path, r, "figure");
    const std::int64_t x = whole(c.at("x_bin")[r], path, r, "x_bin");
    const std::int64_t y = whole(c.at("y_bin")[r], path, r, "y_bin");
    const std::int64_t n = whole(c.at("count")[r], path, r, "count");
    const bool joint = figure == kFigure[0] || figure == kFigure[1];
    const bool heading = figure == kHeadingFigure;
    const bool in_range = joint     ? x < kJointBins && y < kJointBins
                          : heading ? x == 0 && y < kHeadingBins
                                    : figure == kTtcFigure && x < 2 && y <= kTtcBins;
    if (!in_range) {
      throw std::runtime_error(
          fmt::format("{}:{}: no bin ({}, {}) in figure {}", path.string(), r + 2, x, y, figure));
    }
    const auto xi = static_cast<int>(x), yi = static_cast<int>(y);
    if (joint) {
      const auto which = figure == kFigure[0] ? Joint::kAccelerationSpeed : Joint::kSteeringCdd;
      d.joint_count(which, xi, yi) += n;
      totals[static_cast<std::size_t>(which)] += n;
    } else if (heading) {
      d.heading_[static_cast<std::size_t>(yi)] += n;
      totals[4] += n;
    } else {
      d.ttc_count(static_cast<Ttc>(xi), yi) += n;
      totals[static_cast<std::size_t>(2 + xi)] += n;
    }
  }
  if (std::adjacent_find(totals.begin(), totals.end(), std::not_equal_to<>()) != totals.end()) {
    throw std::runtime_error(
        fmt::format("{}: the figures count different numbers of steps ({}); the file is damaged",
                    path.string(), fmt::join(totals, ", ")));
  }
  d.steps_ = totals[0];
  return d;
}

}  // namespace mthrl::metrics
