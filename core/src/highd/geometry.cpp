#include "mthrl/highd/geometry.hpp"

#include <algorithm>
#include <limits>

namespace mthrl::highd {
namespace {

int marking_count(const RecordingMeta& meta, int direction) {
  return static_cast<int>(direction == 1 ? meta.upper_lane_markings.size()
                                         : meta.lower_lane_markings.size());
}

}  // namespace

int lane_count(const RecordingMeta& meta, int direction) {
  return std::max(0, marking_count(meta, direction) - 1);
}

int lane_index(const RecordingMeta& meta, int direction, int id) {
  const int upper = marking_count(meta, 1);
  const int k = direction == 1 ? upper - id : id - (upper + 2);
  return k >= 0 && k < lane_count(meta, direction) ? k : -1;
}

int lane_id(const RecordingMeta& meta, int direction, int k) {
  const int upper = marking_count(meta, 1);
  return direction == 1 ? upper - k : k + upper + 2;
}

DirectionFrame::DirectionFrame(const RecordingMeta& meta, int direction, double x_low,
                               double x_high)
    : direction_(direction), length_(x_high - x_low) {
  const std::vector<double>& m =
      direction == 1 ? meta.upper_lane_markings : meta.lower_lane_markings;
  const int n = highd::lane_count(meta, direction);
  // Lane k's markings in image y, lane 0 next to the median: the last upper lane, the first
  // lower lane.
  auto top = [&](int k) { return m[static_cast<std::size_t>(direction == 1 ? n - 1 - k : k)]; };
  auto bottom = [&](int k) { return m[static_cast<std::size_t>(direction == 1 ? n - k : k + 1)]; };
  x_origin_ = direction == 1 ? x_high : x_low;
  y_origin_ = n > 0 ? (top(0) + bottom(0)) / 2 : 0.0;
  for (int k = 0; k < n; ++k) {
    centre_.push_back(sign() * ((top(k) + bottom(k)) / 2 - y_origin_));
    width_.push_back(bottom(k) - top(k));
  }
}

double DirectionFrame::right_edge() const {
  return lane_centre(lane_count() - 1) + lane_width(lane_count() - 1) / 2;
}

int DirectionFrame::lane_at(double y) const {
  for (int k = 0; k + 1 < lane_count(); ++k) {
    if (y < lane_centre(k) + lane_width(k) / 2) return k;
  }
  return lane_count() - 1;
}

void DirectionFrame::to_frame(double image_x, double image_y, double* x, double* y) const {
  *x = sign() * (image_x - x_origin_);
  *y = sign() * (image_y - y_origin_);
}

void DirectionFrame::to_image(double x, double y, double* image_x, double* image_y) const {
  *image_x = x_origin_ + sign() * x;
  *image_y = y_origin_ + sign() * y;
}

void section_extent(const Recording& recording, double* x_low, double* x_high) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const TrackRow& r : recording.rows) {
    low = std::min(low, r.x);
    high = std::max(high, r.x + r.width);
  }
  *x_low = recording.rows.empty() ? 0.0 : low;
  *x_high = recording.rows.empty() ? 0.0 : high;
}

}  // namespace mthrl::highd
