#include "mthrl/param_layout.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mthrl {

ParamLayout::ParamLayout(std::vector<std::size_t> sizes) : sizes_(std::move(sizes)) {
  offsets_.reserve(sizes_.size());
  for (std::size_t n : sizes_) {
    offsets_.push_back(total_);
    total_ += n;
  }
}

ParamLayout ParamLayout::of(const std::vector<Bounds>& option_params) {
  std::vector<std::size_t> sizes;
  sizes.reserve(option_params.size());
  for (const Bounds& b : option_params) sizes.push_back(b.size());
  return ParamLayout(std::move(sizes));
}

void ParamLayout::check(std::size_t all, int option) const {
  if (all != total_) {
    throw std::invalid_argument(
        fmt::format("ParamLayout: {} parameters given, the layout holds {}", all, total_));
  }
  if (option < 0 || option >= options()) {
    throw std::invalid_argument(
        fmt::format("ParamLayout: option {} outside 0..{}", option, options() - 1));
  }
}

std::span<const double> ParamLayout::slice(std::span<const double> all, int option) const {
  check(all.size(), option);
  return all.subspan(offset(option), size(option));
}

std::span<double> ParamLayout::slice(std::span<double> all, int option) const {
  check(all.size(), option);
  return all.subspan(offset(option), size(option));
}

}  // namespace mthrl
