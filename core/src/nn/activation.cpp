#include "mthrl/nn/activation.hpp"

#include <array>
#include <utility>

#include "name_table.hpp"

namespace mthrl::nn {
namespace {

constexpr std::array<std::pair<Activation, std::string_view>, 6> kNames = {{
    {Activation::kIdentity, "identity"},
    {Activation::kRelu, "relu"},
    {Activation::kLeakyRelu, "leaky_relu"},
    {Activation::kTanh, "tanh"},
    {Activation::kSigmoid, "sigmoid"},
    {Activation::kSoftplus, "softplus"},
}};

}  // namespace

std::string_view to_string(Activation activation) { return detail::name_in(kNames, activation); }

std::optional<Activation> parse_activation(std::string_view name) {
  return detail::value_in<Activation>(kNames, name);
}

}  // namespace mthrl::nn
