#pragma once
// The options and config keys every off-policy actor-critic learner shares (td3, sac; see
// off_policy_actor_critic.hpp). A learner's options struct derives from ActorCriticOptions and
// adds its own fields; its key table includes actor_critic_keys() after its own keys:
//
//   KeyTable<Td3Options> table = {... its own ...};
//   table.include(rl::actor_critic_keys());
//   Td3Options o = table.read(settings);
//
// Keys: those of replay_options.hpp (gamma, batch_size, buffer_size, train.*, target.*); actor.*
// and critic.* (network_keys and optimizer_keys of net_keys.hpp: hidden, activation, lr,
// lr_final, lr_decay_steps, grad_clip). Their defaults are those of the derived struct.

#include <vector>

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"
#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/rl/replay_options.hpp"

namespace mthrl::rl {

struct ActorCriticOptions {
  // Hidden widths and activation; the input and output sizes are set in setup().
  nn::MlpSpec actor = {.widths = {256, 256}, .hidden_activation = nn::Activation::kRelu};
  nn::MlpSpec critic = {.widths = {256, 256}, .hidden_activation = nn::Activation::kRelu};
  nn::AdamOptions actor_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  nn::AdamOptions critic_adam = {.lr = nn::LrSchedule::constant(3e-4)};
  double actor_grad_clip = 0;  // global gradient-norm clips; 0: none
  double critic_grad_clip = 0;
  ReplayOptions replay;
};

MTHRL_API const KeyTable<ActorCriticOptions>& actor_critic_keys();

}  // namespace mthrl::rl
