#pragma once
// Plain stochastic gradient descent: w -= rate * (grad + weight_decay * w).
// State in checkpoints: "<prefix>/steps" (the schedule's position).

#include <string>

#include "mthrl/nn/optimizer.hpp"

namespace mthrl::nn {

struct SgdOptions {
  LrSchedule lr = LrSchedule::constant(1e-2);
  double weight_decay = 0;

  MTHRL_API bool is_valid(std::string* error) const;
};

template <typename T>
class MTHRL_API BasicSgd : public BasicOptimizer<T> {
 public:
  // Throws std::invalid_argument with is_valid's message.
  BasicSgd(ParameterList<T> parameters, const SgdOptions& options);

 private:
  void update(std::size_t index, T rate, std::int64_t update) override;

  SgdOptions options_;
};

extern template class BasicSgd<float>;
extern template class BasicSgd<double>;

using Sgd = BasicSgd<float>;

}  // namespace mthrl::nn
