#pragma once
// Config keys shared by learners for their networks and optimisers.
//
//   keys: rl::network_keys("actor", {256, 128}, "relu")   -> actor.hidden, actor.activation
//         rl::adam_keys("actor", 1e-4)                      -> actor.lr, actor.lr_final,
//                                                              actor.lr_decay_steps,
//                                                              actor.grad_clip
//   read: nn::MlpSpec hidden = rl::read_hidden_network(s, "actor");   // in setup():
//         nn::MlpSpec spec = rl::sized_network(hidden, in, out, nn::Activation::kTanh);
//         nn::AdamOptions adam = rl::read_adam(s, "actor");
//         double clip = s.real("actor.grad_clip");           // 0: no clipping

#include <string>
#include <vector>

#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/settings.hpp"
#include "mthrl/export.hpp"
#include "mthrl/nn/activation.hpp"
#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/mlp.hpp"

namespace mthrl::rl {

MTHRL_API std::vector<KeySpec> network_keys(const std::string& prefix,
                                            std::vector<std::int64_t> hidden,
                                            const std::string& activation);
// The hidden part of a network: widths <prefix>.hidden, activation <prefix>.activation. The
// input and output sizes are only known in setup(): add them with sized_network().
MTHRL_API nn::MlpSpec read_hidden_network(const Settings& settings, const std::string& prefix);
// `hidden` with `inputs` in front, `outputs` at the end and the given output activation.
MTHRL_API nn::MlpSpec sized_network(nn::MlpSpec hidden, int inputs, int outputs,
                                    nn::Activation output_activation);
// The hidden widths alone.
MTHRL_API std::vector<int> read_hidden(const Settings& settings, const std::string& prefix);

// lr decays linearly from <prefix>.lr to <prefix>.lr_final over <prefix>.lr_decay_steps updates
// (0: constant); final defaults to lr.
// `grad_clip` is the default of <prefix>.grad_clip (0: no clipping).
MTHRL_API std::vector<KeySpec> adam_keys(const std::string& prefix, double lr,
                                         double grad_clip = 10.0);
MTHRL_API nn::AdamOptions read_adam(const Settings& settings, const std::string& prefix);

}  // namespace mthrl::rl
