#include "mthrl/rl/net_keys.hpp"

#include "mthrl/config/error.hpp"

namespace mthrl::rl {

std::vector<KeySpec> network_keys(const std::string& prefix, std::vector<std::int64_t> hidden,
                                  const std::string& activation) {
  return {
      KeySpec::int_list(prefix + ".hidden", std::move(hidden))
          .in_range(1, 65536)
          .doc("hidden layer widths of the " + prefix + " network"),
      KeySpec::choice(prefix + ".activation", activation,
                      {"relu", "leaky_relu", "tanh", "sigmoid", "softplus", "identity"})
          .doc("activation of the hidden layers"),
  };
}

std::vector<int> read_hidden(const Settings& s, const std::string& prefix) {
  std::vector<int> hidden;
  for (const std::int64_t w : s.integers(prefix + ".hidden")) hidden.push_back(static_cast<int>(w));
  return hidden;
}

nn::MlpSpec read_hidden_network(const Settings& s, const std::string& prefix) {
  nn::MlpSpec spec;
  spec.widths = read_hidden(s, prefix);
  spec.hidden_activation = *nn::parse_activation(s.string(prefix + ".activation"));
  return spec;
}

nn::MlpSpec sized_network(nn::MlpSpec hidden, int inputs, int outputs,
                          nn::Activation output_activation) {
  hidden.widths.insert(hidden.widths.begin(), inputs);
  hidden.widths.push_back(outputs);
  hidden.output_activation = output_activation;
  return hidden;
}

std::vector<KeySpec> adam_keys(const std::string& prefix, double lr, double grad_clip) {
  return {
      KeySpec::real(prefix + ".lr", lr).above(0).doc("Adam learning rate of the " + prefix),
      KeySpec::real(prefix + ".lr_final", -1)
          .doc("learning rate after lr_decay_steps updates (linear decay); < 0: same as lr"),
      KeySpec::integer(prefix + ".lr_decay_steps", 0)
          .at_least(0)
          .doc("updates over which the learning rate decays; 0: constant"),
      KeySpec::real(prefix + ".grad_clip", grad_clip)
          .at_least(0)
          .doc("global gradient-norm clip of the " + prefix + "; 0: none"),
  };
}

nn::AdamOptions read_adam(const Settings& s, const std::string& prefix) {
  const double lr = s.real(prefix + ".lr");
  const double final = s.real(prefix + ".lr_final");
  nn::AdamOptions adam;
  adam.lr =
      nn::LrSchedule::linear(lr, final < 0 ? lr : final, s.integer(prefix + ".lr_decay_steps"));
  std::string error;
  if (!adam.lr.is_valid(&error)) {
    const std::string key = prefix + ".lr_final";
    throw ConfigError(s.where(key), s.path(key), error);
  }
  return adam;
}

}  // namespace mthrl::rl
