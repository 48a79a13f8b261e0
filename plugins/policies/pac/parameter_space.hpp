#pragma once
// The continuous parameters of all K options as one vector: option k owns the block
// [offset(k), offset(k) + size(k)). The networks work in a normalised space where every
// parameter lies in [-1, 1]; the runner sees physical units (PolicySetup::option_params).

#include <span>
#include <vector>

#include "mthrl/policy.hpp"

namespace mthrl::pac {

class ParameterSpace {
 public:
  ParameterSpace() = default;
  // Throws std::invalid_argument for bounds with low > high or non-finite values.
  explicit ParameterSpace(const std::vector<Bounds>& option_params);

  int options() const { return static_cast<int>(offsets_.size()); }
  int size() const { return static_cast<int>(low_.size()); }  // all parameters
  int offset(int option) const { return offsets_[option]; }
  int size(int option) const { return sizes_[option]; }

  // physical = low + (x + 1) / 2 (high - low); a fixed parameter (low == high) maps to low.
  void to_physical(std::span<const float> normalised, std::vector<double>& physical) const;
  // The inverse, clamped to [-1, 1]; a fixed parameter maps to 0.
  void to_normalised(std::span<const double> physical, std::span<float> normalised) const;

 private:
  std::vector<int> offsets_, sizes_;
  std::vector<double> low_, high_;
};

}  // namespace mthrl::pac
