#include "mthrl/param_layout.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace mthrl {
namespace {

TEST(ParamLayout, BlocksFollowTheOptionOrder) {
  const ParamLayout layout = ParamLayout::of({Bounds{{0}, {1}}, Bounds{}, Bounds{{0, 0}, {1, 1}}});
  ASSERT_EQ(layout.options(), 3);
  EXPECT_EQ(layout.total(), 3u);
  EXPECT_EQ(layout.offset(0), 0u);
  EXPECT_EQ(layout.size(0), 1u);
  EXPECT_EQ(layout.offset(1), 1u);
  EXPECT_EQ(layout.size(1), 0u);
  EXPECT_EQ(layout.offset(2), 1u);
  EXPECT_EQ(layout.size(2), 2u);
}

TEST(ParamLayout, SlicesTheBlockOfOneOption) {
  const ParamLayout layout(std::vector<std::size_t>{1, 1, 2});
  std::vector<double> all = {10, 20, 30, 40};
  const std::span<const double> third = layout.slice(std::span<const double>(all), 2);
  ASSERT_EQ(third.size(), 2u);
  EXPECT_EQ(third[0], 30);
  EXPECT_EQ(third[1], 40);
  layout.slice(std::span<double>(all), 1)[0] = -1;  // a writable view into `all`
  EXPECT_EQ(all[1], -1);
}

TEST(ParamLayout, RefusesAVectorOfAnotherSizeOrAnUnknownOption) {
  const ParamLayout layout(std::vector<std::size_t>{1, 1, 1});
  const std::vector<double> two = {1, 2}, three = {1, 2, 3};
  EXPECT_THROW(layout.slice(std::span<const double>(two), 0), std::invalid_argument);
  EXPECT_THROW(layout.slice(std::span<const double>(three), 3), std::invalid_argument);
  EXPECT_THROW(layout.slice(std::span<const double>(three), -1), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl
