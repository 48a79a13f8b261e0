#include "mthrl/bounds.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace mthrl {
namespace {

using ::testing::HasSubstr;

std::string check_error(const Bounds& b) {
  try {
    b.check("test box");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Bounds, MapsUnitValuesOntoTheBoxAndBack) {
  const Bounds b{{-2.0, 10.0}, {2.0, 30.0}};
  EXPECT_DOUBLE_EQ(b.from_unit(0, -1.0), -2.0);
  EXPECT_DOUBLE_EQ(b.from_unit(0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(b.from_unit(1, 0.0), 20.0);
  EXPECT_DOUBLE_EQ(b.from_unit(1, 0.5), 25.0);
  EXPECT_DOUBLE_EQ(b.to_unit(1, 25.0), 0.5);
  EXPECT_DOUBLE_EQ(b.to_unit(0, -2.0), -1.0);
  std::vector<double> x(2), u(2);
  b.from_unit(std::vector<double>{0.25, -0.75}, x);
  b.to_unit(x, u);
  EXPECT_DOUBLE_EQ(u[0], 0.25);
  EXPECT_DOUBLE_EQ(u[1], -0.75);
}

TEST(Bounds, ClampsOutsideTheUnitIntervalAndTheBox) {
  const Bounds b{{0.0}, {4.0}};
  EXPECT_DOUBLE_EQ(b.from_unit(0, 3.0), 4.0);
  EXPECT_DOUBLE_EQ(b.from_unit(0, -7.0), 0.0);
  EXPECT_DOUBLE_EQ(b.to_unit(0, 9.0), 1.0);
  EXPECT_DOUBLE_EQ(b.to_unit(0, -1.0), -1.0);
}

TEST(Bounds, AFixedComponentMapsToItsValueAndToZero) {
  const Bounds b{{7.5}, {7.5}};
  EXPECT_DOUBLE_EQ(b.from_unit(0, -1.0), 7.5);
  EXPECT_DOUBLE_EQ(b.from_unit(0, 0.9), 7.5);
  EXPECT_DOUBLE_EQ(b.to_unit(0, 7.5), 0.0);
  EXPECT_DOUBLE_EQ(b.to_unit(0, 100.0), 0.0);
}

TEST(Bounds, CheckNamesTheBoxAndTheBadComponent) {
  EXPECT_EQ(check_error(Bounds{{0.0, 1.0}, {1.0, 1.0}}), "");
  EXPECT_THAT(check_error(Bounds{{0.0}, {1.0, 2.0}}),
              HasSubstr("test box: 1 low bounds but 2 high bounds"));
  EXPECT_THAT(check_error(Bounds{{0.0, 3.0}, {1.0, 2.0}}),
              HasSubstr("test box: bound 1 must be finite with low <= high, got [3, 2]"));
  EXPECT_THAT(check_error(Bounds{{NAN}, {1.0}}), HasSubstr("bound 0 must be finite"));
}

TEST(Bounds, VectorFormsRefuseWrongSizes) {
  const Bounds b{{0.0, 0.0}, {1.0, 1.0}};
  std::vector<double> three(3), two(2);
  EXPECT_THROW(b.from_unit(three, two), std::invalid_argument);
  EXPECT_THROW(b.to_unit(two, three), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl
