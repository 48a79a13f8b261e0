#pragma once
// ParamLayout: where each option's parameters sit in a hybrid action's parameter vector.
//
// A hybrid policy (P-AC) outputs the parameters of ALL K options at once (its actor does), so
// PolicyOutput::params and the action of a high-level Transition hold one vector of K blocks in
// option order: option k owns [offset(k), offset(k) + size(k)). A HighAction, what a guidance
// builds from, holds the block of its own option only:
//
//   const ParamLayout layout = ParamLayout::of(setup.option_params);   // sizes of the K blocks
//   std::span<const double> mine = layout.slice(out.params, out.option);
//   action.params.assign(mine.begin(), mine.end());                    // HighAction of option k
//
// An option without parameters has an empty block.

#include <cstddef>
#include <span>
#include <vector>

#include "mthrl/bounds.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

class MTHRL_API ParamLayout {
 public:
  ParamLayout() = default;
  // Block k has sizes[k] parameters.
  explicit ParamLayout(std::vector<std::size_t> sizes);
  // The layout of options whose parameters have these bounds (block k has option_params[k].size()).
  static ParamLayout of(const std::vector<Bounds>& option_params);

  int options() const { return static_cast<int>(sizes_.size()); }
  std::size_t size(int option) const { return sizes_.at(static_cast<std::size_t>(option)); }
  std::size_t offset(int option) const { return offsets_.at(static_cast<std::size_t>(option)); }
  std::size_t total() const { return total_; }

  // Option k's block of `all`. Throws std::invalid_argument when `all` does not have total()
  // values or `option` is not in 0..options()-1.
  std::span<const double> slice(std::span<const double> all, int option) const;
  std::span<double> slice(std::span<double> all, int option) const;

 private:
  void check(std::size_t all, int option) const;

  std::vector<std::size_t> sizes_, offsets_;
  std::size_t total_ = 0;
};

}  // namespace mthrl
