// Same seed, same binary, same numbers; and no threads inside the nets.

#include <gtest/gtest.h>

#include <cstring>

#include "mthrl/hash/fnv1a.hpp"
#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/ops.hpp"
#include "mthrl/nn/target_update.hpp"
#include "mthrl/rl/rng.hpp"
#include "random_matrix.hpp"

namespace mthrl::nn {
namespace {

// FNV-1a over the bytes of every parameter.
std::uint64_t hash_of(const ParameterList<float>& parameters) {
  std::uint64_t hash = hash::kFnv1aBasis;
  for (const Parameter* p : parameters) {
    hash = hash::fnv1a(p->value.data(), sizeof(float) * p->value.size(), hash);
  }
  return hash;
}

// A few TD3-like updates: critic regression, actor through the frozen critic, Polyak targets.
std::uint64_t short_training_run(std::uint64_t seed) {
  rl::Rng rng(seed);
  Mlp actor(MlpSpec{.widths = {6, 32, 2}, .output_activation = Activation::kTanh}, rng);
  Mlp critic(MlpSpec{.widths = {8, 32, 1}}, rng);
  Mlp critic_target = critic;
  Adam actor_adam(actor.parameters(), AdamOptions{.lr = LrSchedule::constant(1e-3)});
  Adam critic_adam(critic.parameters(), AdamOptions{.lr = LrSchedule::constant(1e-3)});
  Tape critic_tape;
  Tape actor_tape;
  for (int step = 0; step < 20; ++step) {
    const Matrix s = testing::random_matrix(16, 6, rng);
    const Matrix a = testing::random_matrix(16, 2, rng);
    const Matrix y = testing::random_matrix(16, 1, rng);
    critic_tape.clear();
    critic_adam.zero_grad();
    critic_tape.backward(mse(critic.forward(critic_tape.input((Matrix(16, 8) << s, a).finished())),
                             critic_tape.input(y)));
    critic_adam.step();
    actor_tape.clear();
    actor_adam.zero_grad();
    {
      FrozenScope frozen(critic);
      const Var states = actor_tape.input(s);
      actor_tape.backward(-mean(critic.forward(concat_cols(states, actor.forward(states)))));
    }
    actor_adam.step();
    polyak_update(critic_target.parameters(), critic.parameters(), 0.005f);
  }
  ParameterList<float> all = actor.parameters();
  all.insert(all.end(), critic_target.parameters().begin(), critic_target.parameters().end());
  return hash_of(all);
}

TEST(NnDeterminism, SameSeedSameBitsOtherSeedOtherBits) {
  const std::uint64_t first = short_training_run(42);
  EXPECT_EQ(short_training_run(42), first);
  EXPECT_NE(short_training_run(43), first);
}

TEST(NnDeterminism, EigenRunsOnOneThread) { EXPECT_EQ(Eigen::nbThreads(), 1); }

}  // namespace
}  // namespace mthrl::nn
