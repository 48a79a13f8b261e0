#pragma once
// Adam (Kingma & Ba 2015) with PyTorch's arithmetic, so hyper-parameters carry over:
//
//   g  = grad + weight_decay * w          (L2 decay; with decoupled_weight_decay (AdamW) instead
//                                          w *= 1 - rate * weight_decay before the update)
//   m  = beta1 m + (1 - beta1) g
//   v  = beta2 v + (1 - beta2) g^2
//   w -= rate / (1 - beta1^t) * m / (sqrt(v) / sqrt(1 - beta2^t) + eps)      t = 1, 2, ...
//
//   nn::Adam adam(critic.parameters(), {.lr = nn::LrSchedule::constant(3e-4)});
//   adam.zero_grad(); tape.backward(loss); adam.step();
//
// State fields (visit_state): "steps", "m/<i>" and "v/<i>" for parameter i.

#include <string>
#include <vector>

#include "mthrl/nn/optimizer.hpp"

namespace mthrl::nn {

struct AdamOptions {
  LrSchedule lr = LrSchedule::constant(1e-3);
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  double weight_decay = 0;
  bool decoupled_weight_decay = false;  // AdamW

  // False with *error naming the field, its value and the limit.
  MTHRL_API bool is_valid(std::string* error) const;
};

template <typename T>
class MTHRL_API BasicAdam : public BasicOptimizer<T> {
 public:
  // Throws std::invalid_argument with is_valid's message.
  BasicAdam(ParameterList<T> parameters, const AdamOptions& options);

  const AdamOptions& options() const { return options_; }
  // First and second moment estimates of parameter i.
  const MatrixR<T>& first_moment(std::size_t i) const { return m_.at(i); }
  const MatrixR<T>& second_moment(std::size_t i) const { return v_.at(i); }

 private:
  void update(std::size_t index, T rate, std::int64_t update) override;
  void visit_rule_state(rl::StateVisitor& v) override;

  AdamOptions options_;
  std::vector<MatrixR<T>> m_;
  std::vector<MatrixR<T>> v_;
};

extern template class BasicAdam<float>;
extern template class BasicAdam<double>;

using Adam = BasicAdam<float>;

}  // namespace mthrl::nn
