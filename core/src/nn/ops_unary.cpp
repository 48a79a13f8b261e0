// Elementwise ops of one operand.

#include "activation_kernels.hpp"
#include "checks.hpp"
#include "mthrl/nn/ops.hpp"

namespace mthrl::nn {
namespace {

using detail::ArrayMapR;
using detail::ConstArrayMapR;

// A recorded elementwise node: its Var, its input and its output buffer.
template <typename T>
struct Unary {
  BasicVar<T> var;
  ConstArrayMapR<T> x;
  ArrayMapR<T> y;
};

template <typename T>
Unary<T> record_unary(BasicVar<T> x, typename BasicNode<T>::Backward backward, T alpha = 0,
                      T beta = 0) {
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y = tape.record(x.rows(), x.cols(), backward, {x});
  BasicNode<T>& n = tape.mutable_node(y);
  n.alpha = alpha;
  n.beta = beta;
  return {y, ConstArrayMapR<T>(x.value().data(), n.rows, n.cols),
          ArrayMapR<T>(n.value, n.rows, n.cols)};
}

// The same three buffers during backward, the output's gradient in place of the output.
template <typename T>
struct UnaryGrad {
  ConstArrayMapR<T> x;
  ConstArrayMapR<T> y;
  ConstArrayMapR<T> g;
};

template <typename T>
UnaryGrad<T> unary_grad(const BasicTape<T>& tape, const BasicNode<T>& n) {
  return {ConstArrayMapR<T>(tape.node(n.inputs[0]).value, n.rows, n.cols),
          ConstArrayMapR<T>(n.value, n.rows, n.cols), ConstArrayMapR<T>(n.grad, n.rows, n.cols)};
}

template <typename T>
void backward_activation(BasicTape<T>& tape, BasicNode<T>& n) {
  n.scratch.resize(n.rows, n.cols);
  detail::activation_backward(n.value, n.grad, n.scratch.data(), n.scratch.size(),
                              static_cast<Activation>(n.option), n.alpha);
  tape.add_to_grad(n.inputs[0], n.scratch);
}

template <typename T>
void backward_exp(BasicTape<T>& tape, BasicNode<T>& n) {
  const UnaryGrad<T> u = unary_grad(tape, n);
  tape.add_to_grad(n.inputs[0], (u.g * u.y).matrix());
}

template <typename T>
void backward_log(BasicTape<T>& tape, BasicNode<T>& n) {
  const UnaryGrad<T> u = unary_grad(tape, n);
  tape.add_to_grad(n.inputs[0], (u.g / u.x).matrix());
}

template <typename T>
void backward_square(BasicTape<T>& tape, BasicNode<T>& n) {
  const UnaryGrad<T> u = unary_grad(tape, n);
  tape.add_to_grad(n.inputs[0], (T(2) * u.g * u.x).matrix());
}

template <typename T>
void backward_clamp(BasicTape<T>& tape, BasicNode<T>& n) {
  const UnaryGrad<T> u = unary_grad(tape, n);
  tape.add_to_grad(n.inputs[0], (u.x >= n.alpha && u.x <= n.beta).select(u.g, T(0)).matrix());
}

template <typename T>
void backward_scale_shift(BasicTape<T>& tape, BasicNode<T>& n) {
  const UnaryGrad<T> u = unary_grad(tape, n);
  tape.add_to_grad(n.inputs[0], (n.alpha * u.g).matrix());
}

}  // namespace

template <typename T>
BasicVar<T> activate(BasicVar<T> x, Activation activation, Scalar<T> leaky_slope) {
  detail::require(leaky_slope >= 0, "activate", "the leaky slope must be >= 0");
  Unary<T> u = record_unary(x, &backward_activation<T>, leaky_slope);
  x.tape().mutable_node(u.var).option = static_cast<int>(activation);
  u.y = u.x;
  detail::activate_in_place(u.y.data(), u.y.size(), activation, leaky_slope);
  return u.var;
}

template <typename T>
BasicVar<T> exp(BasicVar<T> x) {
  Unary<T> u = record_unary(x, &backward_exp<T>);
  u.y = u.x.exp();
  return u.var;
}

template <typename T>
BasicVar<T> log(BasicVar<T> x) {
  Unary<T> u = record_unary(x, &backward_log<T>);
  u.y = u.x.log();
  return u.var;
}

template <typename T>
BasicVar<T> square(BasicVar<T> x) {
  Unary<T> u = record_unary(x, &backward_square<T>);
  u.y = u.x.square();
  return u.var;
}

template <typename T>
BasicVar<T> clamp(BasicVar<T> x, Scalar<T> lo, Scalar<T> hi) {
  detail::require(lo <= hi, "clamp", [&] { return fmt::format("lo {} is above hi {}", lo, hi); });
  Unary<T> u = record_unary(x, &backward_clamp<T>, lo, hi);
  u.y = u.x.max(lo).min(hi);
  return u.var;
}

template <typename T>
BasicVar<T> scale_shift(BasicVar<T> x, Scalar<T> scale, Scalar<T> shift) {
  Unary<T> u = record_unary(x, &backward_scale_shift<T>, scale);
  u.y = scale * u.x + shift;
  return u.var;
}

#define MTHRL_NN_INSTANTIATE(T)                                      \
  template BasicVar<T> activate(BasicVar<T>, Activation, Scalar<T>); \
  template BasicVar<T> exp(BasicVar<T>);                             \
  template BasicVar<T> log(BasicVar<T>);                             \
  template BasicVar<T> square(BasicVar<T>);                          \
  template BasicVar<T> clamp(BasicVar<T>, Scalar<T>, Scalar<T>);     \
  template BasicVar<T> scale_shift(BasicVar<T>, Scalar<T>, Scalar<T>);
MTHRL_NN_INSTANTIATE(float)
MTHRL_NN_INSTANTIATE(double)
#undef MTHRL_NN_INSTANTIATE

}  // namespace mthrl::nn
