#pragma once
// FNV-1a, 64-bit (Fowler, Noll and Vo): the platform's one non-cryptographic hash. It names
// random streams (rl::derive_seed), checksums nn archives (nn/archive.hpp) and fingerprints
// results in tests.
//
//   std::uint64_t h = hash::fnv1a("explore");
//   h = hash::fnv1a(data, size, h);   // continues the hash over more bytes
//
// Fast and well spread, but not for adversarial input: anyone can build collisions.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mthrl::hash {

inline constexpr std::uint64_t kFnv1aBasis = 0xcbf29ce484222325ULL;  // the hash of no bytes
inline constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ULL;

// The hash of `bytes` appended to whatever `hash` is the hash of (by default, nothing).
constexpr std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = kFnv1aBasis) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnv1aPrime;
  }
  return hash;
}

// The same over `size` bytes of raw memory at `data`.
inline std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = kFnv1aBasis) {
  return fnv1a(std::string_view(static_cast<const char*>(data), size), hash);
}

}  // namespace mthrl::hash
