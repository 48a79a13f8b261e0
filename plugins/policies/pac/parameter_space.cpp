#include "parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mthrl::pac {

ParameterSpace::ParameterSpace(const std::vector<Bounds>& option_params) {
  for (const Bounds& b : option_params) {
    if (b.low.size() != b.high.size()) throw std::invalid_argument("pac: low/high sizes differ");
    offsets_.push_back(size());
    sizes_.push_back(static_cast<int>(b.size()));
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!std::isfinite(b.low[i]) || !std::isfinite(b.high[i]) || b.low[i] > b.high[i]) {
        throw std::invalid_argument("pac: parameter bounds must be finite with low <= high");
      }
      low_.push_back(b.low[i]);
      high_.push_back(b.high[i]);
    }
  }
}

void ParameterSpace::to_physical(std::span<const float> x, std::vector<double>& out) const {
  out.resize(low_.size());
  for (std::size_t i = 0; i < low_.size(); ++i) {
    out[i] = low_[i] + (static_cast<double>(x[i]) + 1.0) * 0.5 * (high_[i] - low_[i]);
  }
}

void ParameterSpace::to_normalised(std::span<const double> p, std::span<float> out) const {
  if (p.size() != low_.size() || out.size() != low_.size()) {
    throw std::invalid_argument("pac: parameter vector of the wrong size");
  }
  for (std::size_t i = 0; i < low_.size(); ++i) {
    const double range = high_[i] - low_[i];
    const double x = range > 0 ? 2.0 * (p[i] - low_[i]) / range - 1.0 : 0.0;
    out[i] = static_cast<float>(std::clamp(x, -1.0, 1.0));
  }
}

}  // namespace mthrl::pac
