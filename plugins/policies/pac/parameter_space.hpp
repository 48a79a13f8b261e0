#pragma once
// The continuous parameters of all K options as one vector, laid out by ParamLayout (option k
// owns the block [offset(k), offset(k) + size(k))). The networks work in a normalised space
// where every parameter lies in [-1, 1]; to_physical() maps onto the setup's bounds
// (PolicySetup::option_params), which the runner makes [-1, 1] when it maps onto a guidance's
// state-dependent bounds itself.

#include <span>
#include <vector>

#include "mthrl/policy.hpp"

namespace mthrl::pac {

class ParameterSpace {
 public:
  ParameterSpace() = default;
  // Throws std::invalid_argument for bounds with low > high or non-finite values.
  explicit ParameterSpace(const std::vector<Bounds>& option_params);

  const ParamLayout& layout() const { return layout_; }
  int options() const { return layout_.options(); }
  int size() const { return static_cast<int>(layout_.total()); }  // all parameters
  int offset(int option) const { return static_cast<int>(layout_.offset(option)); }
  int size(int option) const { return static_cast<int>(layout_.size(option)); }

  // physical = low + (x + 1) / 2 (high - low); a fixed parameter (low == high) maps to low.
  void to_physical(std::span<const float> normalised, std::vector<double>& physical) const;
  // The inverse, clamped to [-1, 1]; a fixed parameter maps to 0.
  void to_normalised(std::span<const double> physical, std::span<float> normalised) const;

 private:
  ParamLayout layout_;
  Bounds bounds_;  // of all parameters, in layout order
};

}  // namespace mthrl::pac
