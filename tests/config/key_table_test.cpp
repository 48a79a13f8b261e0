// Key tables: defaults from the options struct, every key type, choice maps, nested and base
// tables, reading validated settings into the struct, rules and their errors.

#include "mthrl/config/key_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "support/read_keys.hpp"

namespace mthrl {
namespace {

enum class Shape { kRound, kSquare };

struct Inner {
  double weight = 1.0;
  std::int64_t steps = 10;
};

struct Middle {
  Inner inner;
  bool on = false;
};

struct Options {
  bool flag = true;
  int count = 3;
  std::int64_t big = 1'000'000'000'000;
  double rate = 0.25;
  std::string label = "x";
  Shape shape = Shape::kSquare;
  bool fast = false;
  std::vector<double> gains = {1.5, 2.5};
  std::vector<int> widths = {64, 32};
  std::vector<std::int64_t> seeds = {7};
  std::optional<double> limit;  // a key with a sentinel: 0 means unset
  // A learner's own default for a shared sub-struct.
  Middle middle = {.inner = {.weight = 4.0, .steps = 20}, .on = true};
};

KeyTable<Inner> inner_keys() {
  KeyTable<Inner> t = {
      KeySpec::real("weight", &Inner::weight).above(0).doc("a weight"),
      KeySpec::integer("steps", &Inner::steps).at_least(0).doc("a count"),
  };
  t.check("weight", [](const Inner& i) {
    return i.weight < 100 ? std::string() : std::string("must be < 100 with these steps");
  });
  return t;
}

KeyTable<Middle> middle_keys() {
  KeyTable<Middle> t = {KeySpec::boolean("on", &Middle::on).doc("a switch")};
  t.include("inner", &Middle::inner, inner_keys());
  return t;
}

KeyTable<Options> option_keys() {
  using O = Options;
  KeyTable<O> t = {
      KeySpec::boolean("flag", &O::flag).doc("a bool"),
      KeySpec::integer("count", &O::count).at_least(0).doc("an int"),
      KeySpec::integer("big", &O::big).doc("a 64-bit int"),
      KeySpec::real("rate", &O::rate).in_range(0, 1).doc("a real"),
      KeySpec::string("label", &O::label).doc("a string"),
      KeySpec::choice("shape", &O::shape, {{"round", Shape::kRound}, {"square", Shape::kSquare}})
          .doc("an enum"),
      KeySpec::choice("speed", &O::fast, {{"slow", false}, {"fast", true}}).doc("a bool choice"),
      KeySpec::real_list("gains", &O::gains).length(2).doc("reals"),
      KeySpec::int_list("widths", &O::widths).at_least(1).doc("ints"),
      KeySpec::int_list("seeds", &O::seeds).doc("64-bit ints"),
      KeySpec::real<O>(
          "limit", [](const O& o) { return o.limit.value_or(0); },
          [](O& o, double v) { o.limit = v != 0 ? std::optional(v) : std::nullopt; })
          .doc("0: none"),
  };
  t.include("middle", &O::middle, middle_keys());
  return t;
}

Options read(const std::string& yaml) { return testing::read_keys(option_keys(), yaml); }

const KeySpec& spec(const std::vector<KeySpec>& specs, const std::string& name) {
  for (const KeySpec& s : specs) {
    if (s.name() == name) return s;
  }
  throw std::logic_error("no key " + name);
}

TEST(KeyTable, DeclaresEveryTypeWithTheStructsDefaults) {
  const std::vector<KeySpec> specs = option_keys().specs();
  std::vector<std::string> names;
  for (const KeySpec& s : specs) names.push_back(s.name());
  EXPECT_EQ(names,
            (std::vector<std::string>{"flag", "count", "big", "rate", "label", "shape", "speed",
                                      "gains", "widths", "seeds", "limit", "middle.on",
                                      "middle.inner.weight", "middle.inner.steps"}));
  EXPECT_EQ(spec(specs, "flag").type(), KeyType::kBool);
  EXPECT_EQ(spec(specs, "flag").default_value(), Value(true));
  EXPECT_EQ(spec(specs, "count").type(), KeyType::kInt);
  EXPECT_EQ(spec(specs, "count").default_value(), Value(std::int64_t{3}));
  EXPECT_EQ(spec(specs, "big").default_value(), Value(std::int64_t{1'000'000'000'000}));
  EXPECT_EQ(spec(specs, "rate").type(), KeyType::kReal);
  EXPECT_EQ(spec(specs, "rate").default_value(), Value(0.25));
  EXPECT_EQ(spec(specs, "rate").describe_range(), "[0, 1]");
  EXPECT_EQ(spec(specs, "label").type(), KeyType::kString);
  EXPECT_EQ(spec(specs, "label").default_value(), Value(std::string("x")));
  EXPECT_EQ(spec(specs, "shape").type(), KeyType::kChoice);
  EXPECT_EQ(spec(specs, "shape").default_value(), Value(std::string("square")));
  EXPECT_EQ(spec(specs, "shape").choices(), (std::vector<std::string>{"round", "square"}));
  EXPECT_EQ(spec(specs, "speed").default_value(), Value(std::string("slow")));
  EXPECT_EQ(spec(specs, "gains").type(), KeyType::kRealList);
  EXPECT_EQ(spec(specs, "gains").default_value(), Value(std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(spec(specs, "gains").required_length(), 2u);
  EXPECT_EQ(spec(specs, "widths").type(), KeyType::kIntList);
  EXPECT_EQ(spec(specs, "widths").default_value(), Value(std::vector<std::int64_t>{64, 32}));
  EXPECT_EQ(spec(specs, "seeds").default_value(), Value(std::vector<std::int64_t>{7}));
  EXPECT_EQ(spec(specs, "limit").default_value(), Value(0.0));
  EXPECT_EQ(spec(specs, "limit").documentation(), "0: none");
}

TEST(KeyTable, NestedTablesTakeThePrefixAndTheOuterStructsDefaults) {
  const std::vector<KeySpec> specs = option_keys().specs();
  // Options{}.middle, not Middle{}: the outer struct's defaults win.
  EXPECT_EQ(spec(specs, "middle.on").default_value(), Value(true));
  EXPECT_EQ(spec(specs, "middle.inner.weight").default_value(), Value(4.0));
  EXPECT_EQ(spec(specs, "middle.inner.weight").describe_range(), "(0, inf)");
  EXPECT_EQ(spec(specs, "middle.inner.steps").default_value(), Value(std::int64_t{20}));
  // The sub-table alone keeps its own names and defaults.
  const std::vector<KeySpec> inner = inner_keys().specs();
  EXPECT_EQ(inner[0].name(), "weight");
  EXPECT_EQ(inner[0].default_value(), Value(1.0));
}

TEST(KeyTable, ReadsDefaultsIntoTheStruct) {
  const Options o = read("{}");
  const Options d;
  EXPECT_EQ(o.flag, d.flag);
  EXPECT_EQ(o.count, d.count);
  EXPECT_EQ(o.big, d.big);
  EXPECT_EQ(o.rate, d.rate);
  EXPECT_EQ(o.label, d.label);
  EXPECT_EQ(o.shape, d.shape);
  EXPECT_EQ(o.fast, d.fast);
  EXPECT_EQ(o.gains, d.gains);
  EXPECT_EQ(o.widths, d.widths);
  EXPECT_EQ(o.seeds, d.seeds);
  EXPECT_FALSE(o.limit.has_value());
  EXPECT_EQ(o.middle.inner.weight, 4.0);
  EXPECT_EQ(o.middle.inner.steps, 20);
  EXPECT_TRUE(o.middle.on);
}

TEST(KeyTable, ReadsEveryKeyIntoItsField) {
  const Options o = read(
      "flag: false\ncount: 9\nbig: -5\nrate: 0.5\nlabel: hello\nshape: round\nspeed: fast\n"
      "gains: [3, 4]\nwidths: [8]\nseeds: [1, 2, 3]\nlimit: 2.5\n"
      "middle: {on: false, inner: {weight: 7, steps: 0}}");
  EXPECT_FALSE(o.flag);
  EXPECT_EQ(o.count, 9);
  EXPECT_EQ(o.big, -5);
  EXPECT_EQ(o.rate, 0.5);
  EXPECT_EQ(o.label, "hello");
  EXPECT_EQ(o.shape, Shape::kRound);
  EXPECT_TRUE(o.fast);
  EXPECT_EQ(o.gains, (std::vector<double>{3, 4}));
  EXPECT_EQ(o.widths, (std::vector<int>{8}));
  EXPECT_EQ(o.seeds, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(o.limit, 2.5);
  EXPECT_FALSE(o.middle.on);
  EXPECT_EQ(o.middle.inner.weight, 7.0);
  EXPECT_EQ(o.middle.inner.steps, 0);
}

TEST(KeyTable, AnIntegerThatDoesNotFitItsFieldIsAConfigError) {
  try {
    read("widths: [8, 4294967296]");
    FAIL() << "2^32 was narrowed into an int";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "test.widths");
    EXPECT_NE(e.message().find("2147483647"), std::string::npos) << e.message();
  }
  EXPECT_THROW(read("count: 3000000000"), ConfigError);
}

TEST(KeyTable, ARuleOfANestedTableFailsAtItsPrefixedKey) {
  try {
    testing::read_keys(option_keys(), "middle: {inner: {weight: 200}}", "high", "f.yaml");
    FAIL() << "the rule did not run";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "high.middle.inner.weight");
    EXPECT_EQ(e.message(), "must be < 100 with these steps");
    EXPECT_EQ(e.where().file, "f.yaml");
  }
}

struct Base {
  double gamma = 0.9;
};
struct Derived : Base {
  int extra = 1;
  Derived() { gamma = 0.5; }  // a derived struct's own default for a base field
};

TEST(KeyTable, ADerivedStructTakesTheTableOfItsBase) {
  const KeyTable<Base> base = {KeySpec::real("gamma", &Base::gamma).in_range(0, 1).doc("")};
  KeyTable<Derived> table = {KeySpec::integer("extra", &Derived::extra).doc("")};
  table.include(base);
  const std::vector<KeySpec> specs = table.specs();
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[1].name(), "gamma");
  EXPECT_EQ(specs[1].default_value(), Value(0.5));
  const Derived o = testing::read_keys(table, "gamma: 0.75\nextra: 4");
  EXPECT_EQ(o.gamma, 0.75);
  EXPECT_EQ(o.extra, 4);
}

TEST(KeyTable, AChoiceMapThatMissesTheDefaultIsAProgrammingError) {
  // Shape::kSquare, the default, has no name: the table does not describe its struct.
  const KeyTable<Options> missing = {
      KeySpec::choice("shape", &Options::shape, {{"round", Shape::kRound}}).doc("")};
  EXPECT_THROW(missing.specs(), std::logic_error);
  EXPECT_THROW(KeySpec::choice("shape", &Options::shape,
                               {{"round", Shape::kRound}, {"round", Shape::kSquare}}),
               std::logic_error);
  EXPECT_THROW(KeySpec::choice("shape", &Options::shape, {}), std::logic_error);
}

}  // namespace
}  // namespace mthrl
