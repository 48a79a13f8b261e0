#include "mthrl/tracking/encoding.hpp"

#include <algorithm>
#include <stdexcept>

namespace mthrl::tracking {

std::size_t encoded_size(int option_count, int points) {
  return static_cast<std::size_t>(option_count + 3 + 3 * points);
}

namespace {

// value * inverse_scale clipped to [-1, 1]; reciprocals keep divisions out of the loop.
float scaled(double value, double inverse_scale) {
  return static_cast<float>(std::clamp(value * inverse_scale, -1.0, 1.0));
}

}  // namespace

void encode_guidance(const MotionGuidance& guidance, int option_count, int points,
                     const EncodingOptions& options, std::span<float> out) {
  if (out.size() != encoded_size(option_count, points)) {
    throw std::invalid_argument("encode_guidance: output size differs from encoded_size()");
  }
  if (guidance.points.empty()) throw std::invalid_argument("encode_guidance: no path point");
  const int option = guidance.observed.option;
  if (option < 0 || option >= option_count) {
    throw std::invalid_argument("encode_guidance: observed option out of range");
  }

  std::fill(out.begin(), out.begin() + option_count, 0.0f);
  out[option] = 1.0f;
  const double ix = 1.0 / options.x_scale, iy = 1.0 / options.y_scale;
  const double ih = 1.0 / options.heading_scale;
  std::size_t i = option_count;
  out[i++] = scaled(guidance.target.x, ix);
  out[i++] = scaled(guidance.target.y, iy);
  out[i++] = scaled(guidance.target.speed, 1.0 / options.speed_scale);
  for (int j = 0; j < points; ++j) {
    const std::size_t k = std::min<std::size_t>(j, guidance.points.size() - 1);
    const PathPoint& p = guidance.points[k];
    out[i++] = scaled(p.x, ix);
    out[i++] = scaled(p.y, iy);
    out[i++] = scaled(p.heading, ih);
  }
}

}  // namespace mthrl::tracking
