#pragma once
// Rng: the platform's one seeded random generator: a policy's streams (exploration, replay
// sampling), network initialisers (nn/init.hpp), env traffic. Never a global one.
//
//   rl::Rng explore(rl::derive_seed(setup.seed, "explore"));   // one stream per purpose
//   double u = explore.uniform();           // [0, 1)
//   double z = explore.normal();            // N(0, 1)
//   int k = explore.uniform_int(4);         // 0..3
//   rl::Rng init(rl::derive_seed(setup.seed, "init"));   // for nn::Mlp initialisers
//
// The generator is xoshiro256** (Blackman & Vigna) seeded through SplitMix64. Its whole state is
// four 64-bit words, so it is saved exactly (StateVisitor::rng), and every deviate is computed
// here rather than by the implementation-defined std:: distributions: the same seed gives the
// same numbers on every platform and standard library. It satisfies UniformRandomBitGenerator.

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "mthrl/export.hpp"

namespace mthrl::rl {

// A seed for an independent stream named `stream`, derived from a run's seed: SplitMix64 of the
// seed mixed with the FNV-1a hash of the name (mthrl/hash/fnv1a.hpp). Different names give
// unrelated streams.
MTHRL_API std::uint64_t derive_seed(std::uint64_t seed, std::string_view stream);

class MTHRL_API Rng {
 public:
  using result_type = std::uint64_t;
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed = 0);

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()();

  double uniform();                              // [0, 1), 53 random bits
  double uniform(double low, double high);       // [low, high)
  int uniform_int(int n);                        // 0..n-1 without modulo bias; n >= 1
  std::uint64_t uniform_index(std::uint64_t n);  // 0..n-1; n >= 1
  double normal();                               // N(0, 1) by Box-Muller (one draw per call)
  bool bernoulli(double p);                      // true with probability p

  const State& state() const { return state_; }
  void set_state(const State& state);  // throws std::invalid_argument for the all-zero state

 private:
  State state_;
};

}  // namespace mthrl::rl
