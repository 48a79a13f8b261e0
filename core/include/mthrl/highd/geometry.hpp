#pragma once
// The lane conventions of highD and the normalisation of a driving direction to the platform's
// frame (scene.hpp: the ego drives towards +x, y grows to the driver's right, lane 0 is the
// leftmost lane, next to the median).
//
// nU upper markings bound nU - 1 upper lanes, nL lower markings nL - 1 lower lanes. laneId counts
// from 1 at the top, the strip above the first marking and the median included, so direction 1
// uses laneIds 2..nU and direction 2 uses nU + 2..nU + nL (2+2 lanes: {2, 3} and {5, 6}; 3+3:
// {2, 3, 4} and {6, 7, 8}). The normalised lane index k (0 = next to the median) is
//   direction 1: k = nU - laneId,      direction 2: k = laneId - (nU + 2).
// Direction 2 moves towards +x with y down: it already is in the platform's frame. Direction 1 is
// turned by 180 degrees (x and y negated, heading + pi), never mirrored: a mirror would swap left
// and right. Both are then shifted so that x = 0 is where the section starts for that direction
// and y = 0 is lane 0's centreline.

#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/highd/recording.hpp"

namespace mthrl::highd {

// Lanes of `direction` (1 or 2) in a recording with these markings.
MTHRL_API int lane_count(const RecordingMeta& meta, int direction);
// The normalised lane index of a laneId, -1 when the laneId is not a lane of `direction`.
MTHRL_API int lane_index(const RecordingMeta& meta, int direction, int lane_id);
// The laneId of normalised lane k of `direction` (0 <= k < lane_count).
MTHRL_API int lane_id(const RecordingMeta& meta, int direction, int k);

// One driving direction of a recording, normalised.
class MTHRL_API DirectionFrame {
 public:
  // `x_low`, `x_high`: the section's extent along image x [m].
  DirectionFrame(const RecordingMeta& meta, int direction, double x_low, double x_high);

  int direction() const { return direction_; }
  double length() const { return length_; }  // section length [m]
  int lane_count() const { return static_cast<int>(centre_.size()); }
  double lane_centre(int k) const { return centre_[static_cast<std::size_t>(k)]; }  // y [m]
  double lane_width(int k) const { return width_[static_cast<std::size_t>(k)]; }
  // Outer edges of the carriageway: lane 0's left edge and the last lane's right edge (y).
  double left_edge() const { return lane_centre(0) - lane_width(0) / 2; }
  double right_edge() const;
  // The lane whose markings contain y (the nearest when y is off the road).
  int lane_at(double y) const;

  // Image point / vector / heading to the normalised frame and back.
  void to_frame(double image_x, double image_y, double* x, double* y) const;
  void to_image(double x, double y, double* image_x, double* image_y) const;
  double sign() const { return direction_ == 1 ? -1.0 : 1.0; }  // of vectors under to_frame

 private:
  int direction_;
  double x_origin_, y_origin_, length_;
  std::vector<double> centre_, width_;
};

// The section's extent along image x: the smallest left and largest right bounding-box edge over
// every row of the recording.
MTHRL_API void section_extent(const Recording& recording, double* x_low, double* x_high);

}  // namespace mthrl::highd
