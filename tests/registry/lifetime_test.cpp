// Objects made by a plugin keep its library mapped. The fixture is built with -fno-gnu-unique:
// GCC's unique symbols would otherwise keep any library with inline statics loaded forever and
// hide an unload bug. So the test first shows that an unreferenced library really is unmapped,
// which makes "still mapped while the object lives" a meaningful observation.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mthrl/registry.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

bool is_mapped(const std::filesystem::path& library) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str().find(std::filesystem::canonical(library).string()) != std::string::npos;
}

std::shared_ptr<Policy> make_object(Registry::Lifetime lifetime, const std::string& fixture) {
  Registry registry(Registry::Options{.plugin_dirs = {testing::fixture_dir(fixture)},
                                      .use_environment = false,
                                      .use_default_dir = false,
                                      .lifetime = lifetime});
  registry.discover();
  return registry.create<Policy>("lifetime", Settings("low"));
  // The registry, and with it its own reference to the library, ends here.
}

TEST(Lifetime, AnObjectKeepsItsLibraryMappedAfterTheRegistryIsGone) {
  const auto library = testing::fixture_dir("lifetime_counted") / "mthrl_policy_lifetime.so";
  ASSERT_FALSE(is_mapped(library));
  std::shared_ptr<Policy> policy = make_object(Registry::Lifetime::kRefCounted, "lifetime_counted");
  EXPECT_TRUE(is_mapped(library));
  // The object's code (in the library) still runs.
  PolicyOutput out;
  float observation[3] = {0, 0, 0};
  policy->act(observation, ActMode::kGreedy, out);
  policy->act(observation, ActMode::kGreedy, out);
  EXPECT_EQ(out.option, 4);
  // Dropping the last reference unloads the library: nothing else was holding it.
  policy.reset();
  EXPECT_FALSE(is_mapped(library));
}

TEST(Lifetime, PinnedLibrariesStayMappedForTheProcess) {
  const auto library = testing::fixture_dir("lifetime_pinned") / "mthrl_policy_lifetime.so";
  ASSERT_FALSE(is_mapped(library));
  make_object(Registry::Lifetime::kPinned, "lifetime_pinned").reset();
  EXPECT_TRUE(is_mapped(library));
}

}  // namespace
}  // namespace mthrl
