// The resolved config holds every key and reads back to the same settings.

#include "mthrl/config/resolved.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "config/config_fixture.hpp"
#include "mthrl/io/atomic_file.hpp"

namespace mthrl {
namespace {

using ResolvedTest = testing::ConfigTest;

TEST_F(ResolvedTest, ListsEveryKeyWithDefaultsAndRoundTrips) {
  ExperimentConfig config =
      validate(write("c.yaml", "high:\n  plugin: fixture\n  label: '3'\n  widths: [8]\n"));
  ConfigNode resolved = resolved_config(config, registry_);
  const ConfigNode* high = resolved.find("high");
  ASSERT_NE(high, nullptr);
  EXPECT_EQ(high->find("plugin")->text(), "fixture");
  EXPECT_EQ(high->find("lanes")->text(), "3");
  EXPECT_EQ(high->find("reward")->find("collision")->text(), "-1");

  auto out = dir_ / "resolved.yaml";
  write_resolved_config(out, config, registry_);
  ExperimentConfig again = validate(out);
  EXPECT_EQ(again.find("high")->settings.values(), config.find("high")->settings.values());
  // Every key is now written by the user: nothing is left to defaults.
  for (const auto& [key, value] : again.find("high")->settings.values()) {
    EXPECT_TRUE(again.find("high")->settings.is_set(key)) << key;
  }
}

TEST_F(ResolvedTest, HasAShapingSectionOnlyWhereTheConfigHasOne) {
  const std::string head = "high: {plugin: fixture}\n";
  EXPECT_EQ(resolved_config(validate(write("c.yaml", head)), registry_).find("shaping"), nullptr);
  const ExperimentConfig config = validate(write("c.yaml", head + "shaping: {}\n"));
  const ConfigNode resolved = resolved_config(config, registry_);
  ASSERT_NE(resolved.find("shaping"), nullptr);
  EXPECT_EQ(resolved.find("shaping")->find("guidance_tracking")->text(), "0");
  auto out = dir_ / "resolved.yaml";
  write_resolved_config(out, config, registry_);
  EXPECT_EQ(validate(out).shaping->values(), config.shaping->values());
}

TEST_F(ResolvedTest, AKeyOmittedAtItsDefaultIsListedOnlyAwayFromIt) {
  // The acceleration refund was added after runs were made with the section and is declared
  // omitted at its default: at 0 it leaves their resolved configs, and so their sweep
  // identities, as they were.
  const std::string head = "high: {plugin: fixture}\nshaping: {guidance_tracking: 1";
  const ConfigNode without = resolved_config(validate(write("c.yaml", head + "}\n")), registry_);
  EXPECT_EQ(without.find("shaping")->find("acceleration_refund"), nullptr);
  EXPECT_EQ(without.find("shaping")->find("violation")->text(), "0");
  const ConfigNode at_zero =
      resolved_config(validate(write("c.yaml", head + ", acceleration_refund: 0}\n")), registry_);
  EXPECT_EQ(at_zero.to_yaml(), without.to_yaml());
  const ExperimentConfig refunded =
      validate(write("c.yaml", head + ", acceleration_refund: 0.25}\n"));
  const ConfigNode with = resolved_config(refunded, registry_);
  ASSERT_NE(with.find("shaping")->find("acceleration_refund"), nullptr);
  EXPECT_EQ(with.find("shaping")->find("acceleration_refund")->text(), "0.25");
  const auto out = dir_ / "resolved.yaml";
  write_resolved_config(out, refunded, registry_);
  EXPECT_EQ(validate(out).shaping->values(), refunded.shaping->values());
}

TEST_F(ResolvedTest, WritingReplacesTheFileAtomically) {
  auto out = dir_ / "resolved.yaml";
  testing::write_file(out, "old contents\n");
  write_resolved_config(out, validate(write("c.yaml", "low: {plugin: fixture}\n")), registry_);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().rfind("low:", 0), 0u);
  // No temporary file is left behind.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(AtomicFile, FailureNamesThePathAndLeavesNoFile) {
  try {
    write_file_atomically("/nonexistent-dir/x.yaml", "data");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent-dir/x.yaml: cannot write", 0), 0u);
  }
}

}  // namespace
}  // namespace mthrl
