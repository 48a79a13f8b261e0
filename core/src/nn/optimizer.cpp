#include "mthrl/nn/optimizer.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "mthrl/rl/state_io.hpp"

namespace mthrl::nn {

template <typename T>
BasicOptimizer<T>::BasicOptimizer(ParameterList<T> parameters, const LrSchedule& schedule)
    : parameters_(std::move(parameters)), schedule_(schedule) {
  std::string error;
  if (!schedule.is_valid(&error)) throw std::invalid_argument("nn optimiser: " + error);
  for (const BasicParameter<T>* p : parameters_) {
    if (p == nullptr) throw std::invalid_argument("nn optimiser: null parameter");
  }
}

template <typename T>
void BasicOptimizer<T>::step() {
  const T rate = static_cast<T>(learning_rate());
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    if (!parameters_[i]->frozen) update(i, rate, steps_ + 1);
  }
  ++steps_;
}

template <typename T>
void BasicOptimizer<T>::zero_grad() {
  for (BasicParameter<T>* p : parameters_) p->zero_grad();
}

template <typename T>
void BasicOptimizer<T>::visit_state(rl::StateVisitor& v) {
  v.integer("steps", steps_);
  visit_rule_state(v);
}

template class BasicOptimizer<float>;
template class BasicOptimizer<double>;

}  // namespace mthrl::nn
