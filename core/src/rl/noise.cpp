#include "mthrl/rl/noise.hpp"

#include <algorithm>
#include <stdexcept>

namespace mthrl::rl {

namespace {

template <typename T>
void add_gaussian_impl(std::span<T> values, double sigma, Rng& rng) {
  if (sigma == 0) return;
  for (T& v : values) v = static_cast<T>(v + sigma * rng.normal());
}

}  // namespace

void add_gaussian(std::span<double> values, double sigma, Rng& rng) {
  add_gaussian_impl(values, sigma, rng);
}

void add_gaussian(std::span<float> values, double sigma, Rng& rng) {
  add_gaussian_impl(values, sigma, rng);
}

void clip(std::span<double> values, std::span<const double> low, std::span<const double> high) {
  if (low.size() != values.size() || high.size() != values.size()) {
    throw std::invalid_argument("rl::clip: values, low and high differ in size");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = std::clamp(values[i], low[i], high[i]);
  }
}

void clip(std::span<double> values, double low, double high) {
  for (double& v : values) v = std::clamp(v, low, high);
}

double clipped_normal(Rng& rng, double sigma, double limit) {
  return std::clamp(sigma * rng.normal(), -limit, limit);
}

}  // namespace mthrl::rl
