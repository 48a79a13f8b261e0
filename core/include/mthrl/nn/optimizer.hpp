#pragma once
// What every optimiser shares: its parameter list, learning-rate schedule and update count, and
// the checkpoint of that state. Adam and Sgd (adam.hpp, sgd.hpp) add their update rule.
//
// step() updates every parameter that is not frozen from its grad, with the rate of the
// schedule at the current update count, then counts the update. A frozen parameter is left
// exactly as it is, and so is its optimiser state (no moment decay).
// step() does not clear gradients: call zero_grad() before the next backward.

#include <cstdint>

#include "mthrl/export.hpp"
#include "mthrl/nn/lr_schedule.hpp"
#include "mthrl/nn/parameter.hpp"

namespace mthrl::rl {
class StateVisitor;  // mthrl/rl/state_io.hpp
}  // namespace mthrl::rl

namespace mthrl::nn {

template <typename T>
class MTHRL_API BasicOptimizer {
 public:
  virtual ~BasicOptimizer() = default;

  void step();
  void zero_grad();

  std::int64_t steps() const { return steps_; }                  // updates made so far
  double learning_rate() const { return schedule_.at(steps_); }  // of the next update
  const ParameterList<T>& parameters() const { return parameters_; }

  // Its state fields (rl/state_io.hpp): "steps" and whatever the rule keeps (see adam.hpp).
  void visit_state(rl::StateVisitor& v);

 protected:
  // Throws std::invalid_argument for an invalid schedule or a null parameter.
  BasicOptimizer(ParameterList<T> parameters, const LrSchedule& schedule);

  // Updates parameter `index` with this rate; `update` counts from 1.
  virtual void update(std::size_t index, T rate, std::int64_t update) = 0;
  // State fields of the update rule beyond the step count; a stateless rule (SGD) has none.
  virtual void visit_rule_state(rl::StateVisitor& /*v*/) {}

 private:
  ParameterList<T> parameters_;
  LrSchedule schedule_;
  std::int64_t steps_ = 0;
};

extern template class BasicOptimizer<float>;
extern template class BasicOptimizer<double>;

}  // namespace mthrl::nn
