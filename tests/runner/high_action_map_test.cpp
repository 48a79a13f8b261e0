#include "mthrl/runner/high_action_map.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mthrl::runner {
namespace {

// Three lane options with one distance each, bounds that depend on the state as
// hybrid_quintic's do.
HighActionSpace lanes(double low, double high) {
  HighActionSpace s;
  for (const char* name : {"left", "keep", "right"}) s.options.push_back({name, {{low}, {high}}});
  return s;
}

TEST(HighActionMap, TellsTheShapeFromTheOptions) {
  EXPECT_EQ(HighActionMap(lanes(10, 50)).shape(), HighShape::kHybrid);
  HighActionSpace discrete;
  discrete.options = {{"left", {}}, {"keep", {}}, {"right", {}}};
  EXPECT_EQ(HighActionMap(discrete).shape(), HighShape::kDiscrete);
  HighActionSpace point;
  point.options = {{"target", {{5, -4}, {60, 4}}}};
  EXPECT_EQ(HighActionMap(point).shape(), HighShape::kContinuous);
  EXPECT_THROW(HighActionMap(HighActionSpace{}), std::invalid_argument);
}

TEST(HighActionMap, GivesThePolicyNormalisedSpaces) {
  const PolicySetup hybrid = HighActionMap(lanes(10, 50)).policy_setup(42, 7);
  EXPECT_EQ(hybrid.observation_size, 42u);
  EXPECT_EQ(hybrid.seed, 7u);
  ASSERT_EQ(hybrid.options, 3);
  ASSERT_EQ(hybrid.option_params.size(), 3u);
  for (const Bounds& b : hybrid.option_params) {
    EXPECT_EQ(b.low, std::vector<double>{-1});
    EXPECT_EQ(b.high, std::vector<double>{1});
  }
  HighActionSpace point;
  point.options = {{"target", {{5, -4}, {60, 4}}}};
  const PolicySetup continuous = HighActionMap(point).policy_setup(42, 7);
  EXPECT_EQ(continuous.options, 0);
  EXPECT_EQ(continuous.continuous.low, (std::vector<double>{-1, -1}));
  EXPECT_EQ(continuous.continuous.high, (std::vector<double>{1, 1}));
}

TEST(HighActionMap, MapsNormalisedParametersOntoTheBoundsOfTheState) {
  const HighActionMap map(lanes(10, 50));
  PolicyOutput out;
  out.option = 2;
  out.params = {-1.0, 0.0, 0.5};  // one distance per option
  HighAction action;
  map.to_action(out, lanes(10, 50), action);
  EXPECT_EQ(action.option, 2);
  ASSERT_EQ(action.params.size(), 1u);
  EXPECT_DOUBLE_EQ(action.params[0], 40.0);
  // The same output at another state: the same fraction of other bounds, no dead zone.
  map.to_action(out, lanes(20, 100), action);
  EXPECT_DOUBLE_EQ(action.params[0], 80.0);
  out.option = 0;
  map.to_action(out, lanes(20, 100), action);
  EXPECT_DOUBLE_EQ(action.params[0], 20.0);
}

TEST(HighActionMap, StoresTheExecutedActionNormalised) {
  const HighActionMap map(lanes(10, 50));
  PolicyOutput selected;
  selected.option = 0;
  selected.params = {0.9, -0.3, 0.2};
  selected.q_values = {1, 2, 3};
  // The guidance executed "keep" at 30 m (an option beyond the road edge became keep).
  const HighAction executed{.option = 1, .params = {30.0}};
  PolicyOutput stored;
  map.to_executed(selected, executed, lanes(10, 50), stored);
  EXPECT_EQ(stored.option, 1);
  EXPECT_EQ(stored.params, (std::vector<double>{0.9, 0.0, 0.2}));  // only the executed block
  EXPECT_EQ(stored.q_values, selected.q_values);
}

TEST(HighActionMap, NeverStoresAValueOutsideTheUnitInterval) {
  const HighActionMap map(lanes(10, 50));
  PolicyOutput selected;
  selected.option = 1;
  selected.params = {0, 1, 0};
  // A path that Ceres lengthened beyond the bound.
  PolicyOutput stored;
  map.to_executed(selected, {.option = 1, .params = {75.0}}, lanes(10, 50), stored);
  EXPECT_EQ(stored.params[1], 1.0);
}

TEST(HighActionMap, ContinuousPoliciesAlwaysUseTheOneOption) {
  HighActionSpace point;
  point.options = {{"target", {{0, -4}, {100, 4}}}};
  const HighActionMap map(point);
  PolicyOutput out;
  out.continuous = {0.0, -0.5};
  HighAction action;
  map.to_action(out, point, action);
  EXPECT_EQ(action.option, 0);
  EXPECT_EQ(action.params, (std::vector<double>{50, -2}));
  PolicyOutput stored;
  map.to_executed(out, {.option = 0, .params = {75, 4}}, point, stored);
  EXPECT_EQ(stored.option, -1);
  EXPECT_EQ(stored.continuous, (std::vector<double>{0.5, 1.0}));
}

TEST(HighActionMap, RefusesAnOptionThatIsNotThere) {
  const HighActionMap map(lanes(10, 50));
  HighAction action;
  EXPECT_THROW(map.to_action(3, std::vector<double>{0, 0, 0}, lanes(10, 50), action),
               std::invalid_argument);
  HighActionSpace fewer = lanes(10, 50);
  fewer.options.pop_back();
  EXPECT_THROW(map.to_action(0, std::vector<double>{0, 0, 0}, fewer, action),
               std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::runner
