#include "mthrl/nn/activation.hpp"

#include <array>
#include <utility>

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

std::string_view to_string(Activation activation) {
  for (const auto& [kind, name] : kNames) {
    if (kind == activation) return name;
  }
  return "unknown";
}

std::optional<Activation> parse_activation(std::string_view name) {
  for (const auto& [kind, known] : kNames) {
    if (known == name) return kind;
  }
  return std::nullopt;
}

}  // namespace mthrl::nn
