#pragma once
// Config keys shared by learners for their networks and optimisers, as key tables
// (mthrl/config/key_table.hpp) to include in a learner's own:
//
//   struct Options { nn::MlpSpec actor = {...}; nn::AdamOptions actor_adam = {...};
//                    double actor_grad_clip = 10; ... };
//   table.include(&Options::actor, rl::network_keys("actor"));      // actor.hidden,
//   actor.activation table.include(rl::optimizer_keys("actor", &Options::actor_adam,
//   &Options::actor_grad_clip));
//                                     // actor.lr, actor.lr_final, actor.lr_decay_steps,
//                                     // actor.grad_clip (0: no clipping)
//   in setup():  nn::MlpSpec spec = rl::sized_network(options.actor, in, out,
//   nn::Activation::kTanh);

#include <string>

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"
#include "mthrl/nn/activation.hpp"
#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/mlp.hpp"

namespace mthrl::rl {

// The hidden part of a network: widths <prefix>.hidden, activation <prefix>.activation. The
// input and output sizes are only known in setup(): add them with sized_network().
MTHRL_API KeyTable<nn::MlpSpec> network_keys(const std::string& prefix);
// `hidden` with `inputs` in front, `outputs` at the end and the given output activation.
MTHRL_API nn::MlpSpec sized_network(nn::MlpSpec hidden, int inputs, int outputs,
                                    nn::Activation output_activation);

// The learning rate decays linearly from <prefix>.lr to <prefix>.lr_final over
// <prefix>.lr_decay_steps updates (0: constant); a final < 0 means lr. Reading fails at lr_final
// for a schedule that LrSchedule::is_valid refuses.
MTHRL_API KeyTable<nn::AdamOptions> adam_keys(const std::string& prefix);

// adam_keys(prefix) into `adam`, then <prefix>.grad_clip (0: no clipping) into `grad_clip`.
template <class T>
KeyTable<T> optimizer_keys(const std::string& prefix, nn::AdamOptions T::*adam,
                           double T::*grad_clip) {
  KeyTable<T> table;
  table.include(adam, adam_keys(prefix));
  table.add(KeySpec::real(prefix + ".grad_clip", grad_clip)
                .at_least(0)
                .doc("global gradient-norm clip of the " + prefix + "; 0: none"));
  return table;
}

}  // namespace mthrl::rl
