#include "mthrl/runner/high_action_map.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mthrl::runner {
namespace {

Bounds unit_box(std::size_t n) {
  return {std::vector<double>(n, -1.0), std::vector<double>(n, 1.0)};
}

std::vector<Bounds> bounds_of(const HighActionSpace& space) {
  std::vector<Bounds> bounds;
  for (const HighActionSpace::Option& o : space.options) bounds.push_back(o.params);
  return bounds;
}

}  // namespace

HighActionMap::HighActionMap(const HighActionSpace& space)
    : layout_(ParamLayout::of(bounds_of(space))) {
  if (space.options.empty()) throw std::invalid_argument("runner: the guidance has no options");
  int with_params = 0;
  for (int k = 0; k < layout_.options(); ++k) with_params += layout_.size(k) > 0 ? 1 : 0;
  shape_ = with_params == 0                             ? HighShape::kDiscrete
           : with_params == 1 && layout_.options() == 1 ? HighShape::kContinuous
                                                        : HighShape::kHybrid;
}

PolicySetup HighActionMap::policy_setup(std::size_t observation_size, std::uint64_t seed) const {
  PolicySetup setup{.observation_size = observation_size, .seed = seed};
  switch (shape_) {
    case HighShape::kDiscrete:
      setup.options = layout_.options();
      break;
    case HighShape::kContinuous:
      setup.continuous = unit_box(layout_.total());
      break;
    case HighShape::kHybrid:
      setup.options = layout_.options();
      for (int k = 0; k < layout_.options(); ++k) {
        setup.option_params.push_back(unit_box(layout_.size(k)));
      }
      break;
  }
  return setup;
}

void HighActionMap::check_space(const HighActionSpace& space) const {
  if (static_cast<int>(space.options.size()) != layout_.options()) {
    throw std::invalid_argument(fmt::format("runner: the guidance now has {} options, not {}",
                                            space.options.size(), layout_.options()));
  }
}

void HighActionMap::to_action(int option, std::span<const double> values,
                              const HighActionSpace& space, HighAction& out) const {
  check_space(space);
  out.option = shape_ == HighShape::kContinuous ? 0 : option;
  if (out.option < 0 || out.option >= layout_.options()) {
    throw std::invalid_argument(
        fmt::format("runner: the high level chose option {} of {}", out.option, layout_.options()));
  }
  const std::span<const double> block = shape_ == HighShape::kDiscrete
                                            ? std::span<const double>{}
                                            : layout_.slice(values, out.option);
  const Bounds& bounds = space.options[static_cast<std::size_t>(out.option)].params;
  out.params.resize(block.size());
  bounds.from_unit(block, out.params);
}

void HighActionMap::to_action(const PolicyOutput& selected, const HighActionSpace& space,
                              HighAction& out) const {
  to_action(selected.option,
            shape_ == HighShape::kContinuous ? selected.continuous : selected.params, space, out);
}

void HighActionMap::to_executed(const PolicyOutput& selected, const HighAction& executed,
                                const HighActionSpace& space, PolicyOutput& out) const {
  check_space(space);
  out = selected;
  const Bounds& bounds = space.options.at(static_cast<std::size_t>(executed.option)).params;
  if (executed.params.size() != bounds.size()) {
    throw std::invalid_argument(
        fmt::format("runner: the executed option {} has {} parameters, "
                    "its bounds {}",
                    executed.option, executed.params.size(), bounds.size()));
  }
  switch (shape_) {
    case HighShape::kDiscrete:
      out.option = executed.option;
      break;
    case HighShape::kContinuous:
      out.option = -1;
      bounds.to_unit(executed.params, out.continuous);
      break;
    case HighShape::kHybrid:
      out.option = executed.option;
      bounds.to_unit(executed.params,
                     layout_.slice(std::span<double>(out.params), executed.option));
      break;
  }
}

}  // namespace mthrl::runner
