// Declared keys: range descriptions and checks, value formatting, settings access.

#include "mthrl/config/key_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mthrl/config/settings.hpp"
#include "mthrl/config/suggest.hpp"

namespace mthrl {
namespace {

TEST(KeySpec, DescribesRanges) {
  EXPECT_EQ(KeySpec::real("a", 1).above(0).describe_range(), "(0, inf)");
  EXPECT_EQ(KeySpec::real("a", 1).in_range(0, 2).describe_range(), "[0, 2]");
  EXPECT_EQ(KeySpec::integer("a", 1).at_most(5).describe_range(), "(-inf, 5]");
  EXPECT_EQ(KeySpec::real("a", 1).describe_range(), "");
  EXPECT_EQ(KeySpec::choice("m", "x", {"x", "y"}).describe_range(), "one of {x, y}");
}

TEST(KeySpec, ChecksBoundsInclusiveAndExclusive) {
  KeySpec spec = KeySpec::real("a", 1).above(0).at_most(2);
  EXPECT_EQ(spec.check(Value(2.0)), "");
  EXPECT_EQ(spec.check(Value(0.0)), "must be > 0, got 0");
  EXPECT_EQ(spec.check(Value(2.5)), "must be <= 2, got 2.5");
  KeySpec below = KeySpec::real("b", 0).below(1);
  EXPECT_EQ(below.check(Value(1.0)), "must be < 1, got 1");
}

TEST(KeySpec, OmissionAtTheDefaultIsKeptByPrefixAndNewDefault) {
  // A key included under a prefix, or bound to a struct's default, stays omitted at it.
  EXPECT_FALSE(KeySpec::real("a", 0).is_omitted_at_default());
  const KeySpec spec = KeySpec::real("a", 0).omitted_at_default();
  EXPECT_TRUE(spec.prefixed("p").is_omitted_at_default());
  EXPECT_TRUE(spec.with_default(Value(0.5)).is_omitted_at_default());
}

TEST(KeySpec, ADefaultOutsideTheChoicesIsAProgrammingError) {
  EXPECT_THROW(KeySpec::choice("m", "z", {"x", "y"}), std::logic_error);
}

TEST(KeySpec, FormatsValuesAsYaml) {
  EXPECT_EQ(format_value(Value(true)), "true");
  EXPECT_EQ(format_value(Value(std::int64_t{-3})), "-3");
  EXPECT_EQ(format_value(Value(0.1)), "0.1");
  EXPECT_EQ(format_value(Value(std::vector<std::int64_t>{256, 128})), "[256, 128]");
  EXPECT_EQ(format_value(Value(HUGE_VAL)), "inf");
}

TEST(Settings, WrongTypeOrUndeclaredKeyIsAProgrammingError) {
  Settings s("env");
  s.put("lanes", std::int64_t{3}, {"f.yaml", 2, 3}, true);
  EXPECT_EQ(s.integer("lanes"), 3);
  EXPECT_THROW(s.real("lanes"), std::logic_error);
  EXPECT_THROW(s.integer("lane"), std::logic_error);
  EXPECT_EQ(s.path("lanes"), "env.lanes");
  EXPECT_EQ(s.where("lanes").to_string(), "f.yaml:2:3");
}

TEST(Suggest, FindsPlausibleTypos) {
  std::vector<std::string> names = {"lanes", "speed_limit", "vc_ratio"};
  EXPECT_EQ(closest_match("lnaes", names), "lanes");
  EXPECT_EQ(closest_match("speedlimit", names), "speed_limit");
  EXPECT_EQ(closest_match("vc", names), "");
  EXPECT_EQ(suggestion("zzz", names), "; expected one of: lanes, speed_limit, vc_ratio");
}

}  // namespace
}  // namespace mthrl
