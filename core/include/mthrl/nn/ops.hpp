#pragma once
// The differentiable ops. Each takes Vars of one tape, records its result on that tape and
// returns it; backward() of the tape then propagates through it. Shapes are (rows, cols) with one
// sample per row; B below is the batch size.
//
//   linear(x, w, b, act)      act(x w + b): x Bxin, w inxout, b 1xout -> Bxout (fused, fast)
//   matmul(a, b)              a b
//   relu, leaky_relu, tanh, sigmoid, softplus, exp, log, square        elementwise
//   clamp(x, lo, hi)          gradient 1 inside (lo, hi), 0 outside
//   scale_shift(x, a, c)      a x + c; also the operators x * 2, 1 - x, -x, x / 4, ...
//   add, sub, mul, div, minimum, maximum   elementwise; the right operand may be broadcast:
//                             same shape, one row 1xC (per column), one column Bx1 (per row) or
//                             1x1. Operators + - * / call the first four.
//   concat_cols(a, b)         [a b]
//   slice_cols(x, begin, n)   columns begin..begin+n-1
//   repeat_rows(x, k)         each row k times in a row: row i*k+j is row i of x
//   reshape(x, rows, cols)    the row-major data viewed with another shape
//   gather(x, index)          Bx1: x(i, index(i)), e.g. Q(s, a_taken)
//   row_max, row_min          Bx1; the gradient goes to the (first) maximal / minimal column
//   sum, mean                 1x1 over all entries
//   row_sum                   Bx1
//   mse(pred, target)         1x1: mean (pred - target)^2
//   huber(pred, target, d)    1x1: mean of 0.5 e^2 for |e| <= d, d (|e| - 0.5 d) beyond
//   gaussian_log_prob(x, mean, log_std)          Bx1: log N(x; mean, exp(log_std)^2), summed
//                             over columns; log_std is BxC or a state-independent 1xC row
//   tanh_log_det_jacobian(u)  Bx1: sum_j log(1 - tanh(u_j)^2), computed stably
//   squashed_gaussian_log_prob(u, mean, log_std)  Bx1: log-density of a = tanh(u) for a
//                             Gaussian u (SAC): gaussian_log_prob - tanh_log_det_jacobian
//   stop_gradient(x)          the value of x, through which no gradient flows
//
// row_argmax() is a plain function (no gradient) for greedy actions.

#include <type_traits>

#include "mthrl/export.hpp"
#include "mthrl/nn/activation.hpp"
#include "mthrl/nn/tape.hpp"

namespace mthrl::nn {

template <typename T>
using Scalar = std::type_identity_t<T>;  // scalar arguments do not take part in deduction

// Affine layer with a fused activation; the gradient of x is computed only when x needs one.
template <typename T>
MTHRL_API BasicVar<T> linear(BasicVar<T> x, BasicVar<T> weight, BasicVar<T> bias,
                             Activation activation = Activation::kIdentity,
                             Scalar<T> leaky_slope = kDefaultLeakySlope);
template <typename T>
MTHRL_API BasicVar<T> matmul(BasicVar<T> a, BasicVar<T> b);

// Elementwise activations. activate() applies one chosen at run time (configs).
template <typename T>
MTHRL_API BasicVar<T> activate(BasicVar<T> x, Activation activation,
                               Scalar<T> leaky_slope = kDefaultLeakySlope);
template <typename T>
BasicVar<T> relu(BasicVar<T> x) {
  return activate(x, Activation::kRelu);
}
template <typename T>
BasicVar<T> leaky_relu(BasicVar<T> x, Scalar<T> slope = kDefaultLeakySlope) {
  return activate(x, Activation::kLeakyRelu, slope);
}
template <typename T>
BasicVar<T> tanh(BasicVar<T> x) {
  return activate(x, Activation::kTanh);
}
template <typename T>
BasicVar<T> sigmoid(BasicVar<T> x) {
  return activate(x, Activation::kSigmoid);
}
template <typename T>
BasicVar<T> softplus(BasicVar<T> x) {
  return activate(x, Activation::kSoftplus);
}
template <typename T>
MTHRL_API BasicVar<T> exp(BasicVar<T> x);
template <typename T>
MTHRL_API BasicVar<T> log(BasicVar<T> x);
template <typename T>
MTHRL_API BasicVar<T> square(BasicVar<T> x);
template <typename T>
MTHRL_API BasicVar<T> clamp(BasicVar<T> x, Scalar<T> lo, Scalar<T> hi);
template <typename T>
MTHRL_API BasicVar<T> scale_shift(BasicVar<T> x, Scalar<T> scale, Scalar<T> shift);

// Elementwise binary ops with a broadcast right operand.
template <typename T>
MTHRL_API BasicVar<T> add(BasicVar<T> a, BasicVar<T> b);
template <typename T>
MTHRL_API BasicVar<T> sub(BasicVar<T> a, BasicVar<T> b);
template <typename T>
MTHRL_API BasicVar<T> mul(BasicVar<T> a, BasicVar<T> b);
template <typename T>
MTHRL_API BasicVar<T> div(BasicVar<T> a, BasicVar<T> b);
template <typename T>
MTHRL_API BasicVar<T> minimum(BasicVar<T> a, BasicVar<T> b);
template <typename T>
MTHRL_API BasicVar<T> maximum(BasicVar<T> a, BasicVar<T> b);

// Columns and rows.
template <typename T>
MTHRL_API BasicVar<T> concat_cols(BasicVar<T> a, BasicVar<T> b);
template <typename T>
MTHRL_API BasicVar<T> slice_cols(BasicVar<T> x, int begin, int count);
template <typename T>
MTHRL_API BasicVar<T> repeat_rows(BasicVar<T> x, int times);
template <typename T>
MTHRL_API BasicVar<T> reshape(BasicVar<T> x, int rows, int cols);
template <typename T>
MTHRL_API BasicVar<T> stop_gradient(BasicVar<T> x);

// Picking and reducing. index has one entry per row of x, each in [0, x.cols()).
template <typename T>
MTHRL_API BasicVar<T> gather(BasicVar<T> x, const Indices& index);
template <typename T>
MTHRL_API BasicVar<T> row_max(BasicVar<T> x);
template <typename T>
MTHRL_API BasicVar<T> row_min(BasicVar<T> x);
template <typename T>
MTHRL_API BasicVar<T> sum(BasicVar<T> x);
template <typename T>
MTHRL_API BasicVar<T> mean(BasicVar<T> x);
template <typename T>
MTHRL_API BasicVar<T> row_sum(BasicVar<T> x);

// Losses and log-densities.
template <typename T>
MTHRL_API BasicVar<T> mse(BasicVar<T> prediction, BasicVar<T> target);
template <typename T>
MTHRL_API BasicVar<T> huber(BasicVar<T> prediction, BasicVar<T> target, Scalar<T> delta = 1);
template <typename T>
MTHRL_API BasicVar<T> gaussian_log_prob(BasicVar<T> x, BasicVar<T> mean, BasicVar<T> log_std);
template <typename T>
MTHRL_API BasicVar<T> tanh_log_det_jacobian(BasicVar<T> u);
template <typename T>
BasicVar<T> squashed_gaussian_log_prob(BasicVar<T> u, BasicVar<T> mean, BasicVar<T> log_std) {
  return sub(gaussian_log_prob(u, mean, log_std), tanh_log_det_jacobian(u));
}

// The column of each row's maximum (the first on ties), written into `out` (resized; no
// allocation when it already has x.rows() entries).
template <typename T>
MTHRL_API void row_argmax(ConstMatrixRef<T> x, Indices& out);

// Operators.
template <typename T>
BasicVar<T> operator+(BasicVar<T> a, BasicVar<T> b) {
  return add(a, b);
}
template <typename T>
BasicVar<T> operator-(BasicVar<T> a, BasicVar<T> b) {
  return sub(a, b);
}
template <typename T>
BasicVar<T> operator*(BasicVar<T> a, BasicVar<T> b) {
  return mul(a, b);
}
template <typename T>
BasicVar<T> operator/(BasicVar<T> a, BasicVar<T> b) {
  return div(a, b);
}
template <typename T>
BasicVar<T> operator-(BasicVar<T> x) {
  return scale_shift(x, Scalar<T>(-1), Scalar<T>(0));
}
template <typename T>
BasicVar<T> operator*(BasicVar<T> x, Scalar<T> s) {
  return scale_shift(x, s, Scalar<T>(0));
}
template <typename T>
BasicVar<T> operator*(Scalar<T> s, BasicVar<T> x) {
  return scale_shift(x, s, Scalar<T>(0));
}
template <typename T>
BasicVar<T> operator/(BasicVar<T> x, Scalar<T> s) {
  return scale_shift(x, Scalar<T>(1) / s, Scalar<T>(0));
}
template <typename T>
BasicVar<T> operator+(BasicVar<T> x, Scalar<T> s) {
  return scale_shift(x, Scalar<T>(1), s);
}
template <typename T>
BasicVar<T> operator+(Scalar<T> s, BasicVar<T> x) {
  return scale_shift(x, Scalar<T>(1), s);
}
template <typename T>
BasicVar<T> operator-(BasicVar<T> x, Scalar<T> s) {
  return scale_shift(x, Scalar<T>(1), -s);
}
template <typename T>
BasicVar<T> operator-(Scalar<T> s, BasicVar<T> x) {
  return scale_shift(x, Scalar<T>(-1), s);
}

}  // namespace mthrl::nn
