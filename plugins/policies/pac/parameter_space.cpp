#include "parameter_space.hpp"

#include <stdexcept>

namespace mthrl::pac {

ParameterSpace::ParameterSpace(const std::vector<Bounds>& option_params)
    : layout_(ParamLayout::of(option_params)) {
  for (const Bounds& b : option_params) {
    b.check("pac: option parameter bounds");
    bounds_.low.insert(bounds_.low.end(), b.low.begin(), b.low.end());
    bounds_.high.insert(bounds_.high.end(), b.high.begin(), b.high.end());
  }
}

void ParameterSpace::to_physical(std::span<const float> x, std::vector<double>& out) const {
  if (x.size() != bounds_.size()) {
    throw std::invalid_argument("pac: parameter vector of the wrong size");
  }
  out.resize(bounds_.size());
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    out[i] = bounds_.from_unit(i, static_cast<double>(x[i]));
  }
}

void ParameterSpace::to_normalised(std::span<const double> p, std::span<float> out) const {
  if (p.size() != bounds_.size() || out.size() != bounds_.size()) {
    throw std::invalid_argument("pac: parameter vector of the wrong size");
  }
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    out[i] = static_cast<float>(bounds_.to_unit(i, p[i]));
  }
}

}  // namespace mthrl::pac
