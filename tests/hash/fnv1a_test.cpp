#include "mthrl/hash/fnv1a.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mthrl::hash {
namespace {

// The published 64-bit FNV-1a test vectors (Fowler, Noll, Vo).
static_assert(fnv1a("") == 0xcbf29ce484222325ULL);
static_assert(fnv1a("a") == 0xaf63dc4c8601ec8cULL);
static_assert(fnv1a("foobar") == 0x85944171f73967e8ULL);

TEST(HashFnv1a, ContinuingOverPiecesEqualsHashingTheWhole) {
  const std::string whole = "mthrl: one hash";
  const std::uint64_t first = fnv1a(whole.substr(0, 6));
  EXPECT_EQ(fnv1a(whole.data() + 6, whole.size() - 6, first), fnv1a(whole));
  EXPECT_NE(fnv1a("ab"), fnv1a("ba"));
}

}  // namespace
}  // namespace mthrl::hash
