// include: composition and --set overrides, the positions their errors report, and the limits
// that keep any input bounded (size, nodes after aliases, depth).

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config/config_fixture.hpp"

namespace mthrl {
namespace {

using ComposerTest = testing::ConfigTest;

TEST_F(ComposerTest, IncludedFilesAreABaseThatTheIncluderOverrides) {
  write("base.yaml", "high:\n  plugin: fixture\n  lanes: 2\n  value: 0.1\n");
  write("more.yaml", "high:\n  lanes: 4\n  mode: exact\n");
  auto method = write("method.yaml", "include: [base.yaml, more.yaml]\nhigh:\n  value: 0.9\n");
  ExperimentConfig config = validate(method);
  const Settings& s = config.find("high")->settings;
  EXPECT_EQ(s.integer("lanes"), 4);  // more.yaml over base.yaml
  EXPECT_EQ(s.real("value"), 0.9);   // the includer over both
  EXPECT_EQ(s.string("mode"), "exact");
  EXPECT_EQ(s.where("lanes").file, (dir_ / "more.yaml").string());
}

TEST_F(ComposerTest, IncludesResolveRelativeToTheIncludingFile) {
  write("methods/base/common.yaml", "high:\n  plugin: fixture\n");
  write("methods/base/mid.yaml", "include: common.yaml\nhigh: {lanes: 6}\n");
  auto top = write("top.yaml", "include: methods/base/mid.yaml\n");
  ExperimentConfig config = validate(top);
  EXPECT_EQ(config.find("high")->settings.integer("lanes"), 6);
}

TEST_F(ComposerTest, AnErrorInAnIncludedFileNamesThatFile) {
  write("base.yaml", "high:\n  plugin: fixture\n  lanes: -1\n");
  ConfigError e = error_of(write("method.yaml", "include: base.yaml\n"));
  EXPECT_EQ(e.where().file, (dir_ / "base.yaml").string());
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 10);
}

TEST_F(ComposerTest, AMissingIncludePointsAtTheIncludeEntry) {
  auto file = write("method.yaml", "include:\n  - base.yaml\n  - nope.yaml\n");
  write("base.yaml", "high: {plugin: fixture}\n");
  ConfigError e = error_of(file);
  EXPECT_EQ(e.where().file, file.string());
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.message(),
            "cannot read config file '" + (dir_ / "nope.yaml").string() + "': no such file");
}

TEST_F(ComposerTest, AnIncludeCycleIsAnError) {
  write("a.yaml", "include: b.yaml\n");
  write("b.yaml", "include: a.yaml\n");
  ConfigError e = error_of(dir_ / "a.yaml");
  EXPECT_EQ(e.where().file, (dir_ / "b.yaml").string());
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 10);
  EXPECT_EQ(e.key_path(), "include");
  EXPECT_EQ(e.message(), "include cycle: '" + (dir_ / "a.yaml").string() + "' includes itself");
}

TEST_F(ComposerTest, AMissingTopLevelFile) {
  ConfigError e = error_of(dir_ / "absent.yaml");
  EXPECT_EQ(std::string(e.what()), (dir_ / "absent.yaml").string() + ": cannot read config file '" +
                                       (dir_ / "absent.yaml").string() + "': no such file");
}

TEST_F(ComposerTest, ADirectoryIsNoConfig) {
  ConfigError e = error_of(dir_);
  EXPECT_EQ(e.message(), "cannot read config file '" + dir_.string() + "': a directory");
}

TEST_F(ComposerTest, AFileLargerThanTheLimitIsRefusedUnread) {
  const auto file = write("big.yaml", std::string(kMaxConfigBytes + 1, '#'));
  ConfigError e = error_of(file);
  EXPECT_EQ(e.message(), fmt::format("config file '{}' is {} bytes, more than the limit of {}",
                                     file.string(), kMaxConfigBytes + 1, kMaxConfigBytes));
}

// Nine lines whose aliases stand for 10^9 nodes: refused at the limit, quickly.
TEST_F(ComposerTest, AliasesThatExpandBeyondTheNodeLimitAreRefused) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    text += fmt::format("a{}: &a{} [", i, i);
    for (int k = 0; k < 10; ++k) text += fmt::format("{}*a{}", k == 0 ? "" : ", ", i - 1);
    text += "]\n";
  }
  ConfigError e = error_of(write("laughs.yaml", text));
  EXPECT_EQ(e.where().file, (dir_ / "laughs.yaml").string());
  EXPECT_THAT(e.message(), ::testing::HasSubstr("expands to more than 100000 nodes"));
}

TEST_F(ComposerTest, NestingBeyondTheDepthLimitIsRefused) {
  ConfigError e = error_of(write("deep.yaml", "a: " + std::string(65, '[') + std::string(65, ']')));
  EXPECT_EQ(e.message(), "nested more than 64 levels deep (the limit)");
  EXPECT_NO_THROW(
      load_config(write("ok.yaml", "a: " + std::string(63, '[') + std::string(63, ']'))));
}

TEST_F(ComposerTest, SetOverridesWinAndCreateSections) {
  auto file = write("c.yaml", "high:\n  plugin: fixture\n  lanes: 2\n");
  ExperimentConfig config = validate(
      file, {"high.lanes=5", "high.widths=[8, 4]", "high.reward.speed=2", "low.plugin=fixture"});
  const Settings& s = config.find("high")->settings;
  EXPECT_EQ(s.integer("lanes"), 5);
  EXPECT_EQ(s.integers("widths"), (std::vector<std::int64_t>{8, 4}));
  EXPECT_EQ(s.real("reward.speed"), 2.0);
  EXPECT_EQ(s.where("lanes").to_string(), "--set:1:12");
  ASSERT_NE(config.find("low"), nullptr);
}

TEST_F(ComposerTest, SetErrorsPointAtTheArgument) {
  const std::string cfg = "high:\n  plugin: fixture\n";
  // Line = which --set (1-based), column = position within it.
  EXPECT_EQ(error_at(cfg, {"high.lanes=2", "high.lanes=0"}),
            "2:12: high.lanes: must be >= 1, got 0");
  EXPECT_EQ(error_at(cfg, {"high.lnes=2"}),
            "1:1: high.lnes: unknown key for policy plugin 'fixture'; did you mean 'lanes'?");
  EXPECT_EQ(error_at(cfg, {"high.widths=[1,x]"}),
            "1:13: high.widths: expected an integer, got 'x'");
  EXPECT_EQ(error_at(cfg, {"high.lanes"}), "1:1: : expected KEY.PATH=VALUE, got 'high.lanes'");
  EXPECT_EQ(error_at(cfg, {"high..lanes=1"}), "1:1: high..lanes: empty name in key path");
  EXPECT_EQ(error_at(cfg, {"high.plugin.x=1"}),
            "1:1: high.plugin.x: cannot set: 'high.plugin' (from " +
                (dir_ / "config.yaml").string() + ":2:11) is not a map");
}

}  // namespace
}  // namespace mthrl
