#pragma once
// Elementwise activations, shared by the standalone ops (relu(x), tanh(x), ...) and by the fused
// bias+activation of linear(). Every activation here has a derivative that is a function of its
// output alone, which is what lets linear() keep only its post-activation output.

#include <optional>
#include <string_view>

#include "mthrl/export.hpp"

namespace mthrl::nn {

enum class Activation { kIdentity, kRelu, kLeakyRelu, kTanh, kSigmoid, kSoftplus };

// The slope of kLeakyRelu for negative inputs when none is given (PyTorch's default).
inline constexpr double kDefaultLeakySlope = 0.01;

// Config names: "identity", "relu", "leaky_relu", "tanh", "sigmoid", "softplus".
MTHRL_API std::string_view to_string(Activation activation);
// The inverse of to_string; std::nullopt for an unknown name.
MTHRL_API std::optional<Activation> parse_activation(std::string_view name);

}  // namespace mthrl::nn
