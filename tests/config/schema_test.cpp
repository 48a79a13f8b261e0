// Every class of config error, with the exact line and column it reports.

#include <gtest/gtest.h>

#include <cmath>

#include "config/config_fixture.hpp"

namespace mthrl {
namespace {

using SchemaTest = testing::ConfigTest;

TEST_F(SchemaTest, AcceptsAValidConfigAndFillsDefaults) {
  ExperimentConfig config = validate(write("ok.yaml",
                                           "high:\n"
                                           "  plugin: fixture\n"
                                           "  value: 0.75\n"
                                           "  widths: [64, 32]\n"
                                           "  reward: {speed: 0.5}\n"));
  ASSERT_EQ(config.sections.size(), 1u);
  const Settings& s = config.find("high")->settings;
  EXPECT_EQ(s.real("value"), 0.75);
  EXPECT_EQ(s.integers("widths"), (std::vector<std::int64_t>{64, 32}));
  EXPECT_EQ(s.real("reward.speed"), 0.5);
  EXPECT_TRUE(s.is_set("value"));
  // Defaults.
  EXPECT_EQ(s.integer("lanes"), 3);
  EXPECT_EQ(s.boolean("verbose"), false);
  EXPECT_EQ(s.string("mode"), "fast");
  EXPECT_EQ(s.real("reward.collision"), -1.0);
  EXPECT_FALSE(s.is_set("lanes"));
  EXPECT_EQ(s.where("value").line, 3);
  EXPECT_EQ(s.where("value").column, 10);
}

TEST_F(SchemaTest, AcceptsDottedNestingAndEveryScalarSpelling) {
  ExperimentConfig config = validate(write("ok.yaml",
                                           "low:\n"
                                           "  plugin: fixture\n"
                                           "  verbose: True\n"
                                           "  label: '42'\n"
                                           "  lanes: +7\n"
                                           "  value: -1e-1\n"
                                           "  reward:\n"
                                           "    collision: -.inf\n"));
  const Settings& s = config.find("low")->settings;
  EXPECT_TRUE(s.boolean("verbose"));
  EXPECT_EQ(s.string("label"), "42");
  EXPECT_EQ(s.integer("lanes"), 7);
  EXPECT_EQ(s.real("value"), -0.1);
  EXPECT_EQ(s.real("reward.collision"), -HUGE_VAL);
}

TEST_F(SchemaTest, YamlSyntaxError) {
  ConfigError e = error_of(write("bad.yaml", "high:\n  plugin: fixture\n  value: [1, 2\n"));
  EXPECT_EQ(e.where().file, (dir_ / "bad.yaml").string());
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.key_path(), "");
  EXPECT_FALSE(e.message().empty());
}

TEST_F(SchemaTest, UnknownSectionSuggestsTheClosest) {
  EXPECT_EQ(error_at("hihg:\n  plugin: fixture\n"),
            "1:1: hihg: unknown section; did you mean 'high'?");
  EXPECT_EQ(error_at("high: {plugin: fixture}\nzzz: 1\n"),
            "2:1: zzz: unknown section; expected one of: env, guidance, high, low, safety, runner, "
            "shaping");
}

TEST_F(SchemaTest, TheShapingSectionIsOptionalAndStrict) {
  const std::string head = "high: {plugin: fixture}\n";
  EXPECT_FALSE(validate(write("c.yaml", head)).shaping.has_value());
  const ExperimentConfig config =
      validate(write("c.yaml", head + "shaping:\n  guidance_tracking: 0.25\n"));
  ASSERT_TRUE(config.shaping.has_value());
  EXPECT_EQ(config.shaping->values().at("guidance_tracking"), Value(0.25));
  EXPECT_EQ(error_at(head + "shaping:\n  guidance_traking: 1\n"),
            "3:3: shaping.guidance_traking: unknown key for the shaping section; did you mean "
            "'guidance_tracking'?");
  EXPECT_EQ(error_at(head + "shaping: {guidance_tracking: -1}\n"),
            "2:30: shaping.guidance_tracking: must be >= 0, got -1");
}

TEST_F(SchemaTest, MissingPluginNamesTheAvailableOnes) {
  EXPECT_EQ(error_at("env:\n  lanes: 3\n"),
            "1:1: env.plugin: missing: name the env plugin (none is installed)");
  EXPECT_EQ(error_at("low:\n  value: 0\n"),
            "1:1: low.plugin: missing: name the policy plugin (available: fixture)");
}

TEST_F(SchemaTest, UnknownPluginSuggestsTheClosest) {
  EXPECT_EQ(error_at("high:\n  plugin: fixtrue\n"),
            "2:11: high.plugin: no policy plugin named 'fixtrue'; did you mean 'fixture'?");
  EXPECT_EQ(error_at("high:\n  plugin: sac\n"),
            "2:11: high.plugin: no policy plugin named 'sac' (available: fixture)");
}

TEST_F(SchemaTest, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(error_at("high:\n  plugin: fixture\n  lnaes: 3\n"),
            "3:3: high.lnaes: unknown key for policy plugin 'fixture'; did you mean 'lanes'?");
  EXPECT_EQ(error_at("high:\n  plugin: fixture\n  reward:\n    colision: -2\n"),
            "4:5: high.reward.colision: unknown key for policy plugin 'fixture'; did you mean "
            "'collision'?");
}

TEST_F(SchemaTest, WrongTypes) {
  const std::string head = "high:\n  plugin: fixture\n";
  EXPECT_EQ(error_at(head + "  lanes: three\n"),
            "3:10: high.lanes: expected an integer, got 'three'");
  EXPECT_EQ(error_at(head + "  lanes: 2.5\n"), "3:10: high.lanes: expected an integer, got '2.5'");
  EXPECT_EQ(error_at(head + "  lanes: '3'\n"), "3:10: high.lanes: expected an integer, got '3'");
  EXPECT_EQ(error_at(head + "  verbose: 1\n"),
            "3:12: high.verbose: expected true or false, got '1'");
  EXPECT_EQ(error_at(head + "  value: fast\n"), "3:10: high.value: expected a number, got 'fast'");
  EXPECT_EQ(error_at(head + "  value: .nan\n"), "3:10: high.value: expected a number, got '.nan'");
  EXPECT_EQ(error_at(head + "  widths: 64\n"), "3:11: high.widths: expected a list, got '64'");
  EXPECT_EQ(error_at(head + "  widths: [64, x]\n"),
            "3:16: high.widths: expected an integer, got 'x'");
  EXPECT_EQ(error_at(head + "  label: [a]\n"), "3:10: high.label: expected a string, got a list");
  EXPECT_EQ(error_at(head + "  reward: 3\n"), "3:11: high.reward: expected a map, got '3'");
  EXPECT_EQ(error_at(head + "  value:\n"), "3:3: high.value: expected a number, got nothing");
  EXPECT_EQ(error_at("high: [fixture]\n"),
            "1:7: high: expected a map with 'plugin: NAME', got a list");
}

TEST_F(SchemaTest, OutOfRange) {
  const std::string head = "high:\n  plugin: fixture\n";
  EXPECT_EQ(error_at(head + "  value: 1.5\n"), "3:10: high.value: must be <= 1, got 1.5");
  EXPECT_EQ(error_at(head + "  lanes: 0\n"), "3:10: high.lanes: must be >= 1, got 0");
  EXPECT_EQ(error_at(head + "  reward: {speed: 0}\n"),
            "3:19: high.reward.speed: must be > 0, got 0");
  EXPECT_EQ(error_at(head + "  widths: [64, 0]\n"), "3:11: high.widths: must be >= 1, got 0");
  EXPECT_EQ(error_at(head + "  gains: [1, 2, 3]\n"),
            "3:10: high.gains: must have 2 elements, got 3");
  EXPECT_EQ(error_at(head + "  widths: []\n"), "3:11: high.widths: must be a non-empty list");
  EXPECT_EQ(error_at(head + "  mode: exactly\n"),
            "3:9: high.mode: must be one of {fast, exact}, got 'exactly'");
  EXPECT_EQ(error_at(head + "  lanes: 99999999999999999999\n"),
            "3:10: high.lanes: integer out of range: 99999999999999999999");
}

TEST_F(SchemaTest, DuplicateKeyPointsAtBothPlaces) {
  auto file = write("dup.yaml", "high:\n  plugin: fixture\n  lanes: 2\n  lanes: 3\n");
  ConfigError e = error_of(file);
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_EQ(e.message(), "duplicate key (first written at " + file.string() + ":3:3)");
}

TEST_F(SchemaTest, TheWholeMessageIsOneLineWithThePosition) {
  auto file = write("one.yaml", "high:\n  plugin: fixture\n  lanes: 0\n");
  ConfigError e = error_of(file);
  EXPECT_EQ(std::string(e.what()), file.string() + ":3:10: high.lanes: must be >= 1, got 0");
}

TEST_F(SchemaTest, MakeSettingsValidatesOneSection) {
  const PluginDescriptor& d = *registry_.find(PluginKind::kPolicy, "fixture").descriptor;
  EXPECT_EQ(make_settings(d, "lanes: 5").integer("lanes"), 5);
  EXPECT_EQ(make_settings(d, "").integer("lanes"), 3);
  try {
    make_settings(d, "lanes: 0", "env", "inline");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "inline:1:8: env.lanes: must be >= 1, got 0");
  }
}

}  // namespace
}  // namespace mthrl
