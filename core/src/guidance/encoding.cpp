#include "mthrl/guidance/encoding.hpp"

#include <algorithm>
#include <stdexcept>

#include "move_points.hpp"

namespace mthrl::guidance {

namespace {

// value * inverse_scale clipped to [-1, 1]. Reciprocals keep divisions out of the loop; clipping
// after the conversion to float gives the same float (rounding is monotonic and +-1 exact) and,
// written as two selects, lets the point loop vectorise.
float scaled(double value, double inverse_scale) {
  const float v = static_cast<float>(value * inverse_scale);
  const float low = v < -1.0f ? -1.0f : v;
  return low > 1.0f ? 1.0f : low;
}

}  // namespace

GuidanceEncoder::GuidanceEncoder(int option_count, int points, const EncodingOptions& options)
    : option_count_(option_count),
      points_(points),
      inverse_x_(1.0 / options.x_scale),
      inverse_y_(1.0 / options.y_scale),
      inverse_heading_(1.0 / options.heading_scale),
      inverse_speed_(1.0 / options.speed_scale) {}

void GuidanceEncoder::check_size(std::span<float> out) const {
  if (out.size() != size()) {
    throw std::invalid_argument("encode_guidance: output size differs from encoded_size()");
  }
}

inline void GuidanceEncoder::encode_point(const PathPoint& p, float* o) const {
  o[0] = scaled(p.x, inverse_x_);
  o[1] = scaled(p.y, inverse_y_);
  o[2] = scaled(p.heading, inverse_heading_);
}

void GuidanceEncoder::repeat_last(std::size_t kept, float* o) const {
  for (std::size_t j = kept; j < static_cast<std::size_t>(points_); ++j) {
    o[3 * j] = o[3 * kept - 3];
    o[3 * j + 1] = o[3 * kept - 2];
    o[3 * j + 2] = o[3 * kept - 1];
  }
}

void GuidanceEncoder::encode_head(const MotionGuidance& guidance, std::span<float> out) const {
  if (guidance.points.empty()) throw std::invalid_argument("encode_guidance: no path point");
  const int option = guidance.observed.option;
  if (option < 0 || option >= option_count_) {
    throw std::invalid_argument("encode_guidance: observed option out of range");
  }
  std::fill(out.begin(), out.begin() + option_count_, 0.0f);
  out[option] = 1.0f;
  out[option_count_] = scaled(guidance.target.x, inverse_x_);
  out[option_count_ + 1] = scaled(guidance.target.y, inverse_y_);
  out[option_count_ + 2] = scaled(guidance.target.speed, inverse_speed_);
}

void GuidanceEncoder::operator()(const MotionGuidance& guidance, std::span<float> out) const {
  check_size(out);
  encode_head(guidance, out);
  const std::size_t kept = std::min(static_cast<std::size_t>(points_), guidance.points.size());
  const PathPoint* p = guidance.points.data();
  float* o = out.data() + option_count_ + 3;
  for (std::size_t j = 0; j < kept; ++j) encode_point(p[j], o + 3 * j);
  repeat_last(kept, o);
}

void GuidanceEncoder::reexpress_and_encode_points(MotionGuidance& guidance, const FrenetOrigin& now,
                                                  std::span<float> out) const {
  check_size(out);
  if (guidance.points.empty()) throw std::invalid_argument("encode_guidance: no path point");
  const std::size_t slots = static_cast<std::size_t>(points_);
  float* o = out.data() + option_count_ + 3;
  detail::move_points(guidance, now, [&](std::size_t k, const PathPoint& p) {
    if (k < slots) encode_point(p, o + 3 * k);
  });
  repeat_last(std::min(slots, guidance.points.size()), o);
}

}  // namespace mthrl::guidance
