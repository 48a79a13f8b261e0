#include "mthrl/bounds.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mthrl {

void Bounds::check(const char* what) const {
  if (low.size() != high.size()) {
    throw std::invalid_argument(
        fmt::format("{}: {} low bounds but {} high bounds", what, low.size(), high.size()));
  }
  for (std::size_t i = 0; i < low.size(); ++i) {
    if (!std::isfinite(low[i]) || !std::isfinite(high[i]) || low[i] > high[i]) {
      throw std::invalid_argument(fmt::format(
          "{}: bound {} must be finite with low <= high, got [{}, {}]", what, i, low[i], high[i]));
    }
  }
}

double Bounds::from_unit(std::size_t i, double u) const {
  return low[i] + 0.5 * (std::clamp(u, -1.0, 1.0) + 1.0) * (high[i] - low[i]);
}

double Bounds::to_unit(std::size_t i, double x) const {
  const double width = high[i] - low[i];
  if (width <= 0) return 0.0;
  return std::clamp(2.0 * (x - low[i]) / width - 1.0, -1.0, 1.0);
}

namespace {

void require_size(std::size_t box, std::size_t a, std::size_t b, const char* call) {
  if (a != box || b != box) {
    throw std::invalid_argument(
        fmt::format("Bounds::{}: sizes {} and {} for a box of {}", call, a, b, box));
  }
}

}  // namespace

void Bounds::from_unit(std::span<const double> unit, std::span<double> physical) const {
  require_size(size(), unit.size(), physical.size(), "from_unit");
  for (std::size_t i = 0; i < size(); ++i) physical[i] = from_unit(i, unit[i]);
}

void Bounds::to_unit(std::span<const double> physical, std::span<double> unit) const {
  require_size(size(), unit.size(), physical.size(), "to_unit");
  for (std::size_t i = 0; i < size(); ++i) unit[i] = to_unit(i, physical[i]);
}

}  // namespace mthrl
