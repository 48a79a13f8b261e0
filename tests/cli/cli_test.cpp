// Smoke tests of the host binary: each verb, each bad plugin, each bad config. Every failure
// must be exactly one line on stderr with exit status 2, never a crash or a stack trace.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "mthrl/registry.hpp"
#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

using testing::fixture_dir;
using ::testing::HasSubstr;
using testing::HostRun;
using testing::read;
using testing::run_host;
using ::testing::StartsWith;

// The plugin-dir arguments for one fixture case.
std::vector<std::string> with(const std::string& fixture, std::vector<std::string> args) {
  args.insert(args.begin(),
              {"--no-default-plugins", "--plugin-dir", fixture_dir(fixture).string()});
  return args;
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Cli, PluginsListsKindNameVersionSummary) {
  HostRun run = run_host(with("good", {"plugins"}));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("KIND"));
  EXPECT_THAT(run.out, ::testing::ContainsRegex("policy +fixture +1\\.2\\.3 +test fixture: outputs "
                                                "a constant"));
}

TEST(Cli, PluginsNameShowsEveryKey) {
  HostRun run = run_host(with("good", {"plugins", "fixture"}));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("value  (real, default 0.5, [-1, 1])"));
  EXPECT_THAT(run.out, HasSubstr("the constant output"));
  EXPECT_THAT(run.out, HasSubstr("widths  (list of int, default [256, 128], [1, inf))"));
  EXPECT_THAT(run.out, HasSubstr("mode  (choice, default fast, one of {fast, exact})"));
  EXPECT_THAT(run.out, HasSubstr("reward.speed  (real, default 0.4, (0, inf))"));
  EXPECT_THAT(run.out, HasSubstr("command: mthrl fixture-echo"));
}

TEST(Cli, PluginsUnknownNameSuggests) {
  HostRun run = run_host(with("good", {"plugins", "fixtrue"}));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: no plugin named 'fixtrue'; did you mean 'fixture'?\n");
}

TEST(Cli, EachBadPluginIsOneLineNamingTheFileWithStatus2) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"no_descriptor", "mthrl_policy_nodescriptor.so: no plugin descriptor"},
      {"wrong_abi", "mthrl_policy_wrongabi.so: incompatible build: plugin ABI version"},
      {"wrong_size", "mthrl_policy_wrongsize.so: incompatible build: sizeof(std::string) is 8"},
      {"wrong_alignment", "mthrl_policy_wrongalign.so: incompatible build: "},
      {"duplicate", "mthrl_policy_fixture_b.so: duplicate policy plugin 'fixture'"},
      {"load_failure", "mthrl_policy_unloadable.so: cannot load library: undefined symbol"}};
  for (const auto& [fixture, expected] : cases) {
    HostRun run = run_host(with(fixture, {"plugins"}));
    EXPECT_EQ(run.status, 2) << fixture;
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_THAT(run.err, StartsWith("mthrl: plugin error: " + fixture_dir(fixture).string()));
    EXPECT_THAT(run.err, HasSubstr(expected));
    EXPECT_EQ(run.out, "") << fixture;
  }
}

TEST(Cli, AThrowingFactoryFailsValidateWithOneLine) {
  auto dir = testing::scratch_dir();
  auto file = testing::write_file(dir / "c.yaml", "high:\n  plugin: throws\n");
  HostRun run = run_host(with("throwing_factory", {"validate", file.string()}));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: plugin error: " +
                         (fixture_dir("throwing_factory") / "mthrl_policy_throws.so").string() +
                         ": policy plugin 'throws' failed to create: deliberate failure in the "
                         "factory\n");
}

TEST(Cli, ValidateAcceptsAGoodConfigWithOverrides) {
  auto dir = testing::scratch_dir();
  auto file = testing::write_file(dir / "c.yaml", "high:\n  plugin: fixture\n");
  HostRun run = run_host(with("good", {"validate", file.string(), "--set", "high.lanes=4"}));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, file.string() + ": OK (high: fixture)\n");
}

TEST(Cli, ValidateReportsFileLineColumnKeyAndSuggestion) {
  auto dir = testing::scratch_dir();
  auto file = testing::write_file(dir / "c.yaml", "high:\n  plugin: fixture\n  lnaes: 4\n");
  HostRun run = run_host(with("good", {"validate", file.string()}));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: config error: " + file.string() +
                         ":3:3: high.lnaes: unknown key for policy plugin 'fixture'; did you mean "
                         "'lanes'?\n");
}

TEST(Cli, ValidateReportsABadOverride) {
  auto dir = testing::scratch_dir();
  auto file = testing::write_file(dir / "c.yaml", "high:\n  plugin: fixture\n");
  HostRun run = run_host(with("good", {"validate", file.string(), "--set", "high.value=7"}));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: config error: --set:1:12: high.value: must be <= 1, got 7\n");
}

TEST(Cli, ValidateWritesAndPrintsTheResolvedConfig) {
  auto dir = testing::scratch_dir();
  auto file = testing::write_file(dir / "c.yaml", "low:\n  plugin: fixture\n  lanes: 2\n");
  HostRun run = run_host(with(
      "good", {"validate", file.string(), "--print", "--resolved", (dir / "r.yaml").string()}));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("lanes: 2"));
  EXPECT_THAT(run.out, HasSubstr("collision: -1"));
  EXPECT_EQ(read(dir / "r.yaml"), run.out);
}

TEST(Cli, ValidateMissingFile) {
  HostRun run = run_host(with("good", {"validate", "/no/such.yaml"}));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err,
            "mthrl: config error: /no/such.yaml: cannot read config file "
            "'/no/such.yaml': no such file\n");
}

TEST(Cli, APluginDirThatDoesNotExistIsAnError) {
  HostRun run = run_host({"--plugin-dir", "/no/such/dir", "plugins"});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: --plugin-dir /no/such/dir: no such directory\n");
}

TEST(Cli, PluginCommandsReceiveTheirArguments) {
  HostRun run = run_host(with("good", {"fixture-echo", "--x", "1", "--help"}));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "echo:--x|1|--help\n");
}

TEST(Cli, APluginCommandFailureIsOneLine) {
  HostRun run = run_host(with("good", {"fixture-echo", "--fail"}));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: fixture-echo: asked to fail\n");
}

TEST(Cli, UnknownCommandSuggests) {
  HostRun run = run_host(with("good", {"valdiate", "x.yaml"}));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "mthrl: unknown command 'valdiate'; did you mean 'validate'?\n");
}

TEST(Cli, NoCommandIsAUsageError) {
  HostRun run = run_host(with("good", {}));
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("A subcommand is required"));
}

TEST(Cli, VersionAndHelp) {
  HostRun version = run_host(with("good", {"--version"}));
  EXPECT_EQ(version.status, 0);
  EXPECT_THAT(version.out, StartsWith("mthrl "));
  HostRun help = run_host(with("good", {"--help"}));
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("validate"));
  EXPECT_THAT(help.out, HasSubstr("fixture-echo"));
}

// Every shipped config validates against the bundled plugins, and resolves to a config that
// validates again (so `--resolved` output can always be fed back to the host).
// Builds with MTHRL_ONLY_PLUGINS lack plugins that the shipped configs and READMEs name.
constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;
constexpr const char* kNeedsAllPlugins = "needs every plugin; this build has MTHRL_ONLY_PLUGINS";

TEST(Configs, EveryShippedConfigValidates) {
  if (!kAllPlugins) GTEST_SKIP() << kNeedsAllPlugins;
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(MTHRL_SOURCE_DIR) / "configs")) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().parent_path().filename() == "sweeps") continue;  // sweep files: below
    auto resolved = testing::scratch_dir() / "resolved.yaml";
    HostRun run = run_host({"validate", entry.path().string(), "--resolved", resolved.string()});
    EXPECT_EQ(run.status, 0) << entry.path() << ": " << run.err;
    HostRun again = run_host({"validate", resolved.string()});
    EXPECT_EQ(again.status, 0) << entry.path() << " resolved: " << again.err;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

// Every shipped sweep file plans: each of its runs validates (`mthrl sweep --list` runs nothing).
// From a scratch directory that holds what table2.yaml's highD-format test reads, made by the
// command its comment gives.
TEST(Configs, EveryShippedSweepFilePlans) {
  if (!kAllPlugins) GTEST_SKIP() << kNeedsAllPlugins;
  const std::filesystem::path configs = std::filesystem::path(MTHRL_SOURCE_DIR) / "configs";
  const std::filesystem::path here = std::filesystem::current_path();
  const std::filesystem::path root = testing::scratch_dir("root");
  std::filesystem::current_path(root);
  ASSERT_EQ(run_host({"export-highd", "--out", "data/highd-synthetic", "--episodes", "8",
                      "--duration", "60", "--vc-ratio", "0.5", "--seed", "7"})
                .status,
            0);
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(configs / "sweeps")) {
    const auto out = testing::scratch_dir() / "sweep";
    HostRun run = run_host({"sweep", entry.path().string(), "--list", "--out", out.string()});
    EXPECT_EQ(run.status, 0) << entry.path() << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << entry.path();
    ++checked;
  }
  std::filesystem::current_path(here);
  EXPECT_GE(checked, 3);  // table2.yaml, tuning.yaml, smoke.yaml
}

// Each bundled plugin's README names every key the plugin declares, so the documented keys stay
// true to the code (plugins/<kind>s/<name>/README.md; guidance and safety are not pluralised).
TEST(PluginDocs, EveryDeclaredKeyIsInThePluginsReadme) {
  if (!kAllPlugins) GTEST_SKIP() << kNeedsAllPlugins;
  Registry registry(Registry::Options{.use_environment = false});
  registry.discover();
  const std::map<PluginKind, std::string> folder = {{PluginKind::kEnv, "envs"},
                                                    {PluginKind::kPolicy, "policies"},
                                                    {PluginKind::kGuidance, "guidance"},
                                                    {PluginKind::kSafety, "safety"}};
  int plugins = 0;
  for (const PluginInfo& info : registry.plugins()) {
    const PluginDescriptor& d = *info.descriptor;
    const auto readme = std::filesystem::path(MTHRL_SOURCE_DIR) / "plugins" / folder.at(d.kind) /
                        d.name / "README.md";
    ASSERT_TRUE(std::filesystem::exists(readme)) << readme;
    const std::string text = read(readme);
    for (const KeySpec& key : d.keys) {
      EXPECT_NE(text.find(key.name()), std::string::npos) << readme << " lacks key " << key.name();
    }
    ++plugins;
  }
  EXPECT_GE(plugins, 10);
}

TEST(Cli, TheReadmePluginExampleLoadsAndValidates) {
  HostRun show = run_host(with("readme_example", {"plugins", "constant"}));
  EXPECT_EQ(show.status, 0) << show.err;
  EXPECT_THAT(show.out, HasSubstr("acceleration  (real, default 0, [-3, 3])"));
  auto dir = testing::scratch_dir();
  auto file = testing::write_file(dir / "c.yaml", "low: {plugin: constant, acceleration: 1.5}\n");
  HostRun run = run_host(with("readme_example", {"validate", file.string()}));
  EXPECT_EQ(run.status, 0) << run.err;
}

}  // namespace
}  // namespace mthrl
