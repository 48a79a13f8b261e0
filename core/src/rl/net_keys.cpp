#include "mthrl/rl/net_keys.hpp"

#include <utility>
#include <vector>

namespace mthrl::rl {

KeyTable<nn::MlpSpec> network_keys(const std::string& prefix) {
  std::vector<std::pair<std::string, nn::Activation>> activations;
  for (nn::Activation a :
       {nn::Activation::kRelu, nn::Activation::kLeakyRelu, nn::Activation::kTanh,
        nn::Activation::kSigmoid, nn::Activation::kSoftplus, nn::Activation::kIdentity}) {
    activations.emplace_back(nn::to_string(a), a);
  }
  return {
      KeySpec::int_list(prefix + ".hidden", &nn::MlpSpec::widths)
          .in_range(1, 65536)
          .doc("hidden layer widths of the " + prefix + " network"),
      KeySpec::choice(prefix + ".activation", &nn::MlpSpec::hidden_activation, activations)
          .doc("activation of the hidden layers"),
  };
}

nn::MlpSpec sized_network(nn::MlpSpec hidden, int inputs, int outputs,
                          nn::Activation output_activation) {
  hidden.widths.insert(hidden.widths.begin(), inputs);
  hidden.widths.push_back(outputs);
  hidden.output_activation = output_activation;
  return hidden;
}

KeyTable<nn::AdamOptions> adam_keys(const std::string& prefix) {
  KeyTable<nn::LrSchedule> rate = {
      KeySpec::real("lr", &nn::LrSchedule::initial)
          .above(0)
          .doc("Adam learning rate of the " + prefix),
      // A constant schedule shows -1, "same as lr"; lr is written first.
      KeySpec::real<nn::LrSchedule>(
          "lr_final", [](const nn::LrSchedule& s) { return s.final == s.initial ? -1.0 : s.final; },
          [](nn::LrSchedule& s, double final) { s.final = final < 0 ? s.initial : final; })
          .doc("learning rate after lr_decay_steps updates (linear decay); < 0: same as lr"),
      KeySpec::integer("lr_decay_steps", &nn::LrSchedule::decay_steps)
          .at_least(0)
          .doc("updates over which the learning rate decays; 0: constant"),
  };
  rate.check("lr_final", [](const nn::LrSchedule& s) {
    std::string error;
    s.is_valid(&error);
    return error;
  });
  KeyTable<nn::AdamOptions> table;
  table.include(prefix, &nn::AdamOptions::lr, rate);
  return table;
}

}  // namespace mthrl::rl
