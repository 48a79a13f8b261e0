// Regression losses and the log-densities of Gaussian policies.

#include <cmath>
#include <numbers>

#include "activation_kernels.hpp"
#include "checks.hpp"
#include "mthrl/nn/ops.hpp"

namespace mthrl::nn {
namespace {

using detail::ConstArrayMapR;

// d(loss)/d(error) per element for the mean losses, before the 1/n of the mean.
struct MseDerivative {
  template <typename T>
  static auto of(const ConstArrayMapR<T>& error, T) {
    return T(2) * error;
  }
};
struct HuberDerivative {
  template <typename T>
  static auto of(const ConstArrayMapR<T>& error, T delta) {
    return error.max(-delta).min(delta);
  }
};

// loss = mean f(prediction - target); the target gets the negated gradient of the prediction.
template <typename T, typename Derivative>
void backward_mean_loss(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& p = tape.node(n.inputs[0]);
  const BasicNode<T>& t = tape.node(n.inputs[1]);
  n.scratch.resize(p.rows, p.cols);
  n.scratch =
      ConstMatrixMap<T>(p.value, p.rows, p.cols) - ConstMatrixMap<T>(t.value, t.rows, t.cols);
  const ConstArrayMapR<T> error(n.scratch.data(), p.rows, p.cols);
  const T scale = n.grad[0] / static_cast<T>(p.rows * p.cols);
  tape.add_to_grad(n.inputs[0], (scale * Derivative::of(error, n.alpha)).matrix());
  tape.add_to_grad(n.inputs[1], (-scale * Derivative::of(error, n.alpha)).matrix());
}

template <typename T, typename Derivative>
BasicVar<T> record_mean_loss(BasicVar<T> prediction, BasicVar<T> target, T constant, T value) {
  BasicTape<T>& tape = prediction.tape();
  const BasicVar<T> y = tape.record(1, 1, &backward_mean_loss<T, Derivative>, {prediction, target});
  BasicNode<T>& n = tape.mutable_node(y);
  n.alpha = constant;
  n.value[0] = value;
  return y;
}

template <typename T>
T log_sqrt_two_pi() {
  return static_cast<T>(0.5 * std::log(2 * std::numbers::pi));
}

template <typename T>
void backward_gaussian_log_prob(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& x = tape.node(n.inputs[0]);
  const BasicNode<T>& mu = tape.node(n.inputs[1]);
  const BasicNode<T>& log_std = tape.node(n.inputs[2]);
  T* gx = x.needs_grad ? tape.grad_to_add(n.inputs[0]).data() : nullptr;
  T* gmu = mu.needs_grad ? tape.grad_to_add(n.inputs[1]).data() : nullptr;
  T* gls = log_std.needs_grad ? tape.grad_to_add(n.inputs[2]).data() : nullptr;
  const int cols = x.cols;
  for (int i = 0; i < x.rows; ++i) {
    const int ls_row = log_std.rows == 1 ? 0 : i;
    for (int j = 0; j < cols; ++j) {
      const int k = i * cols + j;
      const T ls = log_std.value[ls_row * cols + j];
      const T inv_std = std::exp(-ls);
      const T z = (x.value[k] - mu.value[k]) * inv_std;
      if (gx != nullptr) gx[k] -= n.grad[i] * z * inv_std;
      if (gmu != nullptr) gmu[k] += n.grad[i] * z * inv_std;
      if (gls != nullptr) gls[ls_row * cols + j] += n.grad[i] * (z * z - T(1));
    }
  }
}

template <typename T>
void backward_tanh_log_det(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& u = tape.node(n.inputs[0]);
  const ConstArrayMapR<T> values(u.value, u.rows, u.cols);
  tape.add_to_grad(
      n.inputs[0],
      (T(-2) * values.tanh()).matrix().cwiseProduct(n.grad_map().replicate(1, u.cols)));
}

}  // namespace

template <typename T>
BasicVar<T> mse(BasicVar<T> prediction, BasicVar<T> target) {
  detail::require_same_shape(prediction, target, "mse");
  const T value = (prediction.value() - target.value()).squaredNorm() /
                  static_cast<T>(prediction.rows() * prediction.cols());
  return record_mean_loss<T, MseDerivative>(prediction, target, T(0), value);
}

template <typename T>
BasicVar<T> huber(BasicVar<T> prediction, BasicVar<T> target, Scalar<T> delta) {
  detail::require_same_shape(prediction, target, "huber");
  detail::require(delta > 0, "huber",
                  [&] { return fmt::format("delta must be > 0, got {}", delta); });
  const auto error = (prediction.value() - target.value()).array().abs();
  const T value =
      (error <= delta).select(T(0.5) * error.square(), delta * (error - T(0.5) * delta)).mean();
  return record_mean_loss<T, HuberDerivative>(prediction, target, delta, value);
}

template <typename T>
BasicVar<T> gaussian_log_prob(BasicVar<T> x, BasicVar<T> mean, BasicVar<T> log_std) {
  detail::require_same_shape(x, mean, "gaussian_log_prob");
  detail::require((log_std.rows() == x.rows() || log_std.rows() == 1) && log_std.cols() == x.cols(),
                  "gaussian_log_prob", [&] {
                    return fmt::format("log_std {} must be {} or 1x{}", detail::shape(log_std),
                                       detail::shape(x), x.cols());
                  });
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y =
      tape.record(x.rows(), 1, &backward_gaussian_log_prob<T>, {x, mean, log_std});
  T* out = tape.mutable_node(y).value;
  const ConstMatrixMap<T> xv = x.value();
  const ConstMatrixMap<T> mv = mean.value();
  const ConstMatrixMap<T> lv = log_std.value();
  for (int i = 0; i < x.rows(); ++i) {
    const int ls_row = lv.rows() == 1 ? 0 : i;
    T total = 0;
    for (int j = 0; j < x.cols(); ++j) {
      const T z = (xv(i, j) - mv(i, j)) * std::exp(-lv(ls_row, j));
      total += T(-0.5) * z * z - lv(ls_row, j) - log_sqrt_two_pi<T>();
    }
    out[i] = total;
  }
  return y;
}

template <typename T>
BasicVar<T> tanh_log_det_jacobian(BasicVar<T> u) {
  BasicTape<T>& tape = u.tape();
  const BasicVar<T> y = tape.record(u.rows(), 1, &backward_tanh_log_det<T>, {u});
  const auto values = u.value().array();
  // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)), exact where tanh(u)^2 rounds to 1.
  const auto softplus = (T(-2) * values).max(T(0)) + (T(-2) * values.abs()).exp().log1p();
  MatrixMap<T>(tape.mutable_node(y).value, u.rows(), 1) =
      (T(2) * (T(std::numbers::ln2) - values - softplus)).rowwise().sum().matrix();
  return y;
}

#define MTHRL_NN_INSTANTIATE(T)                                                  \
  template BasicVar<T> mse(BasicVar<T>, BasicVar<T>);                            \
  template BasicVar<T> huber(BasicVar<T>, BasicVar<T>, Scalar<T>);               \
  template BasicVar<T> gaussian_log_prob(BasicVar<T>, BasicVar<T>, BasicVar<T>); \
  template BasicVar<T> tanh_log_det_jacobian(BasicVar<T>);
MTHRL_NN_INSTANTIATE(float)
MTHRL_NN_INSTANTIATE(double)
#undef MTHRL_NN_INSTANTIATE

}  // namespace mthrl::nn
