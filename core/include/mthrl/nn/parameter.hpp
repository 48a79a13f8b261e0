#pragma once
// A trainable matrix: its value, the gradient that Tape::backward accumulates into it, and a
// frozen flag.
//
// A frozen parameter still takes part in forward passes and still passes gradients through to
// whatever feeds it (the actor behind a critic), but backward leaves its `grad` untouched and
// optimisers skip it. That is the actor update of P-AC, TD3 and SAC:
//
//   critic.set_frozen(true);                  // or nn::FrozenScope scope(critic);
//   auto loss = -mean(critic.forward(concat_cols(s, actor.forward(s))));
//   tape.backward(loss);                      // actor grads filled, critic grads unchanged
//
// Gradients accumulate across backward passes until zero_grad(), as in PyTorch.

#include <string>
#include <vector>

#include "mthrl/nn/matrix.hpp"

namespace mthrl::nn {

template <typename T>
struct BasicParameter {
  BasicParameter(std::string name, int rows, int cols)
      : name(std::move(name)),
        value(MatrixR<T>::Zero(rows, cols)),
        grad(MatrixR<T>::Zero(rows, cols)) {}

  void zero_grad() { grad.setZero(); }

  std::string name;  // unique within its module, e.g. "layer0.weight"
  MatrixR<T> value;
  MatrixR<T> grad;  // same shape as value
  bool frozen = false;
};

// Non-owning: the parameters an optimiser updates, a checkpoint saves, a target network tracks.
template <typename T>
using ParameterList = std::vector<BasicParameter<T>*>;

using Parameter = BasicParameter<float>;

}  // namespace mthrl::nn
