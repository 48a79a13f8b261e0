// The registry against real plugin libraries: a good one and one of each way to be unusable.

#include "mthrl/registry.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "mthrl/config/schema.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

using testing::fixture_dir;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

Registry::Options only(std::vector<std::filesystem::path> dirs) {
  return Registry::Options{
      .plugin_dirs = std::move(dirs), .use_environment = false, .use_default_dir = false};
}

// The PluginError discover() throws for a directory holding one bad fixture.
PluginError discover_error(const std::string& fixture) {
  Registry registry(only({fixture_dir(fixture)}));
  try {
    registry.discover();
  } catch (const PluginError& e) {
    return e;
  }
  ADD_FAILURE() << "fixture '" << fixture << "' was accepted";
  return PluginError("", "");
}

TEST(Registry, LoadsAGoodPluginAndItsDescriptor) {
  Registry registry(only({fixture_dir("good")}));
  registry.discover();
  std::vector<PluginInfo> plugins = registry.plugins();
  ASSERT_EQ(plugins.size(), 1u);
  const PluginDescriptor& d = *plugins[0].descriptor;
  EXPECT_EQ(d.kind, PluginKind::kPolicy);
  EXPECT_EQ(d.name, "fixture");
  EXPECT_EQ(d.version, "1.2.3");
  EXPECT_EQ(d.keys.size(), 9u);
  EXPECT_EQ(plugins[0].file.filename(), "mthrl_policy_fixture.so");
  EXPECT_NE(registry.find_command("fixture-echo"), nullptr);
  EXPECT_EQ(registry.find_command("no-such-command"), nullptr);
}

TEST(Registry, CreatesObjectsWithValidatedSettings) {
  Registry registry(only({fixture_dir("good")}));
  registry.discover();
  const PluginDescriptor& d = *registry.find(PluginKind::kPolicy, "fixture").descriptor;
  auto policy = registry.create<Policy>("fixture", make_settings(d, "value: -0.25"));
  PolicyOutput out;
  policy->act({}, ActMode::kGreedy, out);
  ASSERT_EQ(out.continuous.size(), 1u);
  EXPECT_EQ(out.continuous[0], -0.25);
}

TEST(Registry, UnknownNameListsTheAvailableOnesWithASuggestion) {
  Registry registry(only({fixture_dir("good")}));
  registry.discover();
  try {
    registry.find(PluginKind::kPolicy, "fixtur");
    FAIL() << "found a plugin that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "no policy plugin named 'fixtur'; did you mean 'fixture'?");
  }
  try {
    registry.find(PluginKind::kEnv, "highway");
    FAIL() << "found a plugin that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "no env plugin named 'highway' (no env plugin is installed)");
  }
}

TEST(Registry, RejectsALibraryWithoutDescriptor) {
  PluginError e = discover_error("no_descriptor");
  EXPECT_EQ(e.file().filename(), "mthrl_policy_nodescriptor.so");
  EXPECT_THAT(e.reason(), HasSubstr("no plugin descriptor"));
}

TEST(Registry, RejectsAnotherAbiVersion) {
  PluginError e = discover_error("wrong_abi");
  EXPECT_EQ(e.file().filename(), "mthrl_policy_wrongabi.so");
  EXPECT_EQ(e.reason(),
            fmt::format("incompatible build: plugin ABI version {} (host expects {}); rebuild the "
                        "plugin against this SDK",
                        kAbiVersion + 1, kAbiVersion));
}

TEST(Registry, RejectsAPluginBuiltAgainstOtherSdkHeaders) {
  PluginError e = discover_error("other_headers");
  EXPECT_EQ(e.file().filename(), "mthrl_policy_otherheaders.so");
  const std::uint64_t host = host_handshake().sdk_headers_hash;
  EXPECT_EQ(e.reason(), fmt::format("incompatible build: built against other SDK headers (header "
                                    "hash {:016x} in the plugin, {:016x} in the host); rebuild "
                                    "the plugin against this SDK",
                                    host ^ 0x5a5a5a5a5a5a5a5aull, host));
}

TEST(Registry, HashesTheSdkHeaders) {
  // A constant would accept every plugin: the hash is a digest, with bits set in both halves.
  const std::uint64_t hash = host_handshake().sdk_headers_hash;
  EXPECT_NE(hash >> 32, 0u);
  EXPECT_NE(hash & 0xffffffffu, 0u);
}

// create<T> accepts only the four plugin interfaces.
template <class T>
concept Creatable = requires(const Registry& r, const Settings& s) {
  r.create<T>("x", s);
};
static_assert(Creatable<Env> && Creatable<Policy> && Creatable<Guidance> && Creatable<Safety>);
static_assert(!Creatable<PluginObject> && !Creatable<int>);

TEST(Registry, RejectsAWrongTypeSize) {
  PluginError e = discover_error("wrong_size");
  EXPECT_EQ(e.file().filename(), "mthrl_policy_wrongsize.so");
  EXPECT_EQ(e.reason(),
            "incompatible build: sizeof(std::string) is 8 in the plugin, 32 in the host");
}

TEST(Registry, RejectsAWrongEigenAlignment) {
  PluginError e = discover_error("wrong_alignment");
  EXPECT_EQ(e.file().filename(), "mthrl_policy_wrongalign.so");
  // Where the host's -march gives Eigen 32-byte vectors the layouts already differ; without AVX
  // only the EIGEN_MAX_ALIGN_BYTES marker does.
  EXPECT_THAT(e.reason(),
              MatchesRegex("incompatible build: (alignof\\(Eigen::Vector4d\\)|"
                           "EIGEN_MAX_ALIGN_BYTES) is 16 in the plugin, 32 in the host"));
}

TEST(Registry, RejectsADuplicateNameAndNamesBothFiles) {
  PluginError e = discover_error("duplicate");
  EXPECT_EQ(e.file().filename(), "mthrl_policy_fixture_b.so");
  EXPECT_THAT(e.reason(), HasSubstr("duplicate policy plugin 'fixture': also provided by "));
  EXPECT_THAT(e.reason(), HasSubstr("mthrl_policy_fixture_a.so"));
}

TEST(Registry, ReportsALibraryThatFailsToLoad) {
  PluginError e = discover_error("load_failure");
  EXPECT_EQ(e.file().filename(), "mthrl_policy_unloadable.so");
  EXPECT_EQ(e.reason(),
            "cannot load library: undefined symbol: mthrl_fixture_symbol_nobody_defines");
}

TEST(Registry, ReportsAFileThatIsNotALibrary) {
  auto dir = testing::scratch_dir();
  testing::write_file(dir / "mthrl_env_garbage.so", "not an ELF file");
  Registry registry(only({dir}));
  try {
    registry.discover();
    FAIL() << "garbage was loaded";
  } catch (const PluginError& e) {
    EXPECT_EQ(e.file(), dir / "mthrl_env_garbage.so");
    EXPECT_THAT(e.reason(), HasSubstr("cannot load library: "));
  }
}

TEST(Registry, AFactoryThatThrowsIsAPluginErrorNamingTheFile) {
  Registry registry(only({fixture_dir("throwing_factory")}));
  registry.discover();
  try {
    registry.create<Policy>("throws", Settings("high"));
    FAIL() << "the factory did not throw";
  } catch (const PluginError& e) {
    EXPECT_EQ(e.file().filename(), "mthrl_policy_throws.so");
    EXPECT_EQ(e.reason(),
              "policy plugin 'throws' failed to create: deliberate failure in the factory");
  }
}

TEST(Registry, AFailedDiscoveryRegistersNothing) {
  Registry registry(only({fixture_dir("good"), fixture_dir("wrong_abi")}));
  EXPECT_THROW(registry.discover(), PluginError);
  EXPECT_TRUE(registry.plugins().empty());
}

TEST(Registry, SearchesPluginDirsThenEnvironmentThenNextToTheBinary) {
  ::setenv("MTHRL_PLUGIN_PATH", "/env/one::/env/two", 1);
  Registry registry(Registry::Options{.plugin_dirs = {"/cli/a", "/cli/b"}});
  std::vector<std::filesystem::path> path = registry.search_path();
  ::unsetenv("MTHRL_PLUGIN_PATH");
  ASSERT_EQ(path.size(), 5u);
  EXPECT_EQ(path[0], "/cli/a");
  EXPECT_EQ(path[1], "/cli/b");
  EXPECT_EQ(path[2], "/env/one");
  EXPECT_EQ(path[3], "/env/two");
  // The test binary lives in build/tests/, so "next to the binary" is build/lib/mthrl/plugins.
  EXPECT_EQ(std::filesystem::weakly_canonical(path[4]),
            std::filesystem::weakly_canonical(testing::binary_dir() / "lib/mthrl/plugins"));
}

TEST(Registry, EnvironmentPathIsSearched) {
  ::setenv("MTHRL_PLUGIN_PATH", fixture_dir("good").c_str(), 1);
  Registry registry(Registry::Options{.use_default_dir = false});
  registry.discover();
  ::unsetenv("MTHRL_PLUGIN_PATH");
  EXPECT_EQ(registry.plugins().size(), 1u);
}

TEST(Registry, AnEarlierDirectoryIsSearchedFirst) {
  // Both directories hold a 'fixture' policy: the error blames the one found second.
  Registry registry(only({fixture_dir("good"), fixture_dir("duplicate")}));
  try {
    registry.discover();
    FAIL() << "duplicate accepted";
  } catch (const PluginError& e) {
    EXPECT_EQ(e.file().filename(), "mthrl_policy_fixture_a.so");
    EXPECT_THAT(e.reason(), HasSubstr("good/mthrl_policy_fixture.so"));
  }
}

TEST(Registry, TheSameFileThroughTwoDirectoriesIsOnePlugin) {
  Registry registry(only({fixture_dir("good"), fixture_dir("good") / ".." / "good"}));
  registry.discover();
  EXPECT_EQ(registry.plugins().size(), 1u);
}

}  // namespace
}  // namespace mthrl
