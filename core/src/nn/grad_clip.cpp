#include "mthrl/nn/grad_clip.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace mthrl::nn {

template <typename T>
T grad_norm(const ParameterList<T>& parameters) {
  double total = 0;  // in double: a float sum over ~1e5 squares loses digits
  for (const BasicParameter<T>* p : parameters)
    total += p->grad.template cast<double>().squaredNorm();
  return static_cast<T>(std::sqrt(total));
}

template <typename T>
T clip_grad_norm(const ParameterList<T>& parameters, T max_norm) {
  if (!(max_norm > 0)) {
    throw std::invalid_argument(
        fmt::format("nn::clip_grad_norm: max_norm must be > 0, got {}", max_norm));
  }
  const T norm = grad_norm(parameters);
  if (norm > max_norm) {
    const T scale = max_norm / (norm + T(1e-6));
    for (BasicParameter<T>* p : parameters) p->grad *= scale;
  }
  return norm;
}

template float grad_norm(const ParameterList<float>&);
template double grad_norm(const ParameterList<double>&);
template float clip_grad_norm(const ParameterList<float>&, float);
template double clip_grad_norm(const ParameterList<double>&, double);

}  // namespace mthrl::nn
