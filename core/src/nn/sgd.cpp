#include "mthrl/nn/sgd.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace mthrl::nn {

bool SgdOptions::is_valid(std::string* error) const {
  std::string message;
  if (!lr.is_valid(&message)) {
    message = "lr: " + message;
  } else if (!(std::isfinite(weight_decay) && weight_decay >= 0)) {
    message = fmt::format("weight_decay must be finite and >= 0, got {}", weight_decay);
  } else {
    return true;
  }
  if (error != nullptr) *error = message;
  return false;
}

namespace {

const SgdOptions& validated(const SgdOptions& options) {
  std::string error;
  if (!options.is_valid(&error)) throw std::invalid_argument("nn::SgdOptions: " + error);
  return options;
}

}  // namespace

template <typename T>
BasicSgd<T>::BasicSgd(ParameterList<T> parameters, const SgdOptions& options)
    : BasicOptimizer<T>(std::move(parameters), validated(options).lr), options_(options) {}

template <typename T>
void BasicSgd<T>::update(std::size_t index, T rate, std::int64_t /*update*/) {
  BasicParameter<T>& p = *this->parameters()[index];
  p.value -= rate * (p.grad + static_cast<T>(options_.weight_decay) * p.value);
}

template class BasicSgd<float>;
template class BasicSgd<double>;

}  // namespace mthrl::nn
