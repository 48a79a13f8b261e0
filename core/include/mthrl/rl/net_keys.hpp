#pragma once
// Config keys shared by learners for their networks and optimisers.
//
//   keys: rl::network_keys("actor", {256, 128}, "relu")   -> actor.hidden, actor.activation
//         rl::adam_keys("actor", 1e-4)                      -> actor.lr, actor.lr_final,
//                                                              actor.lr_decay_steps,
//                                                              actor.grad_clip
//   read: nn::MlpSpec spec = rl::read_network(s, "actor", in, out, nn::Activation::kTanh);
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
// widths = {inputs, <prefix>.hidden..., outputs}, hidden activation <prefix>.activation.
MTHRL_API nn::MlpSpec read_network(const Settings& settings, const std::string& prefix, int inputs,
                                   int outputs, nn::Activation output_activation);
// The hidden widths alone.
MTHRL_API std::vector<int> read_hidden(const Settings& settings, const std::string& prefix);

// lr decays linearly from <prefix>.lr to <prefix>.lr_final over <prefix>.lr_decay_steps updates
// (0: constant); final defaults to lr.
MTHRL_API std::vector<KeySpec> adam_keys(const std::string& prefix, double lr);
MTHRL_API nn::AdamOptions read_adam(const Settings& settings, const std::string& prefix);

}  // namespace mthrl::rl
