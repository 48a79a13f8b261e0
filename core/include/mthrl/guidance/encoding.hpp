#pragma once
// The fixed-size normalised view of a guidance for the low level's extended state z = (s, G_u).
//
// Layout, for K options and g points:
//   [0, K)             one-hot of guidance.observed.option
//   K, K+1, K+2        target x / x_scale, y / y_scale, speed / speed_scale
//   K+3+3j .. K+5+3j   point j: x / x_scale, y / y_scale, heading / heading_scale, j = 0..g-1
// Every entry is clipped to [-1, 1]. Once update() has dropped passed points, fewer than g
// remain; the last one is repeated into the free slots (the path ends there), so the layout never
// changes during T_h.

#include <span>

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"

namespace mthrl::guidance {

struct EncodingOptions {
  double x_scale = 100.0;                     // [m]: 4 s of path at 25 m/s
  double y_scale = 8.0;                       // [m]: two lane widths
  double heading_scale = 0.7853981633974483;  // [rad]: pi/4
  double speed_scale = 40.0;                  // [m/s]: highway-env's MAX_SPEED
};

inline std::size_t encoded_size(int option_count, int points) {
  return static_cast<std::size_t>(option_count + 3 + 3 * points);
}

// The encoding of one layout (K = option_count, g = points), with the reciprocals of the scales
// computed once: what a guidance plugin calls every low-level step.
class MTHRL_API GuidanceEncoder {
 public:
  GuidanceEncoder(int option_count, int points, const EncodingOptions& options);
  std::size_t size() const { return encoded_size(option_count_, points_); }
  // Writes the encoding of `guidance` into `out`. Throws std::invalid_argument when
  // out.size() != size(), the guidance has no point, or its observed option is not in [0, K).
  void operator()(const MotionGuidance& guidance, std::span<float> out) const;

  // The two halves of update() + operator(), for an update that relabels between them (see
  // PathGuidanceBase::update_and_encode). reexpress_and_encode_points() is reexpress(guidance,
  // now) that writes the point entries of `out` while it moves the points, so each point is
  // read once; it throws as reexpress() does, or when out.size() != size(). encode_head() then
  // writes the one-hot and target entries, with operator()'s checks of the guidance.
  void reexpress_and_encode_points(MotionGuidance& guidance, const FrenetOrigin& now,
                                   std::span<float> out) const;
  void encode_head(const MotionGuidance& guidance, std::span<float> out) const;

 private:
  void check_size(std::span<float> out) const;
  // Entries 3k..3k+2 of `o` (the point part of the output) for point k.
  void encode_point(const PathPoint& p, float* o) const;
  // Repeats point kept - 1 into the free slots kept..points-1.
  void repeat_last(std::size_t kept, float* o) const;

  int option_count_;
  int points_;
  double inverse_x_, inverse_y_, inverse_heading_, inverse_speed_;
};

}  // namespace mthrl::guidance
