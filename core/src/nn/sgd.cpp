#include "mthrl/nn/sgd.hpp"

#include "option_checks.hpp"

namespace mthrl::nn {

bool SgdOptions::is_valid(std::string* error) const {
  return detail::no_problem(detail::lr_and_decay_problem(lr, weight_decay), error);
}

template <typename T>
BasicSgd<T>::BasicSgd(ParameterList<T> parameters, const SgdOptions& options)
    : BasicOptimizer<T>(std::move(parameters), detail::validated(options, "nn::SgdOptions").lr),
      options_(options) {}

template <typename T>
void BasicSgd<T>::update(std::size_t index, T rate, std::int64_t /*update*/) {
  BasicParameter<T>& p = *this->parameters()[index];
  p.value -= rate * (p.grad + static_cast<T>(options_.weight_decay) * p.value);
}

template class BasicSgd<float>;
template class BasicSgd<double>;

}  // namespace mthrl::nn
