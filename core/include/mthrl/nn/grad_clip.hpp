#pragma once
// Global-norm gradient clipping (Pascanu et al. 2013), as PyTorch's clip_grad_norm_.

#include "mthrl/export.hpp"
#include "mthrl/nn/parameter.hpp"

namespace mthrl::nn {

// The L2 norm of all the gradients together. When it exceeds max_norm (> 0), every gradient is
// scaled by max_norm / (norm + 1e-6). Returns the norm before clipping (for logging).
template <typename T>
MTHRL_API T clip_grad_norm(const ParameterList<T>& parameters, T max_norm);

// The same norm without clipping.
template <typename T>
MTHRL_API T grad_norm(const ParameterList<T>& parameters);

}  // namespace mthrl::nn
