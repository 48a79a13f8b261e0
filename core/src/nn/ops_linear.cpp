// linear() and matmul(): the matrix products, where nearly all the time of a train step goes.
// Both work on plain row-major maps of preallocated node buffers (products.hpp).

#include "activation_kernels.hpp"
#include "checks.hpp"
#include "mthrl/nn/ops.hpp"
#include "products.hpp"

namespace mthrl::nn {
namespace {

template <typename T>
void backward_linear(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& x = tape.node(n.inputs[0]);
  const BasicNode<T>& w = tape.node(n.inputs[1]);
  const bool bias_grad = tape.node(n.inputs[2]).needs_grad;
  const auto activation = static_cast<Activation>(n.option);
  // One pass over the rows: the gradient before the activation, dz = dy * f'(y), in place of dy
  // (the identity needs none), and its column sums into the bias gradient while the row is in
  // cache. In place saves a cold buffer's worth of memory traffic; dy is not kept.
  const T* dz_data = n.grad;
  n.grad_overwritten = activation != Activation::kIdentity;
  T* db = bias_grad ? tape.grad_to_add(n.inputs[2]).data() : nullptr;
  for (int i = 0; i < n.rows; ++i) {
    const Eigen::Index at = static_cast<Eigen::Index>(i) * n.cols;
    if (activation != Activation::kIdentity) {
      detail::activation_backward(n.value + at, n.grad + at, n.grad + at, n.cols, activation,
                                  n.alpha);
    }
    if (db != nullptr) {
      detail::ArrayMap<T>(db, n.cols) += detail::ConstArrayMap<T>(dz_data + at, n.cols);
    }
  }
  const ConstMatrixMap<T> dz(dz_data, n.rows, n.cols);
  if (w.needs_grad) {
    const auto dw = tape.grad_target(n.inputs[1]);
    detail::transposed_product(dw.map, !dw.fresh, x.value_map(), dz, n.scratch);
  }
  if (x.needs_grad) {
    const auto dx = tape.grad_target(n.inputs[0]);
    detail::product_transposed(dx.map, !dx.fresh, dz, w.value_map(), n.staging);
  }
}

template <typename T>
void backward_matmul(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& a = tape.node(n.inputs[0]);
  const BasicNode<T>& b = tape.node(n.inputs[1]);
  const ConstMatrixMap<T> g = n.grad_map();
  if (a.needs_grad) {
    const auto da = tape.grad_target(n.inputs[0]);
    detail::product_transposed(da.map, !da.fresh, g, b.value_map(), n.staging);
  }
  if (b.needs_grad) {
    const auto db = tape.grad_target(n.inputs[1]);
    detail::transposed_product(db.map, !db.fresh, a.value_map(), g, n.scratch);
  }
}

}  // namespace

template <typename T>
BasicVar<T> linear(BasicVar<T> x, BasicVar<T> weight, BasicVar<T> bias, Activation activation,
                   Scalar<T> leaky_slope) {
  detail::require(x.cols() == weight.rows(), "linear", [&] {
    return fmt::format("input {} does not fit weight {}", detail::shape(x), detail::shape(weight));
  });
  detail::require(bias.rows() == 1 && bias.cols() == weight.cols(), "linear", [&] {
    return fmt::format("bias {} does not fit weight {}", detail::shape(bias),
                       detail::shape(weight));
  });
  detail::require(leaky_slope >= 0, "linear", "the leaky slope must be >= 0");
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y =
      tape.record(x.rows(), weight.cols(), &backward_linear<T>, {x, weight, bias});
  BasicNode<T>& n = tape.mutable_node(y);
  n.option = static_cast<int>(activation);
  n.alpha = leaky_slope;
  // Bias and activation are applied as the product writes its output: one pass over it.
  detail::product(MatrixMap<T>(n.value, n.rows, n.cols), x.value(), weight.value(),
                  {.bias = bias.value().data(), .activation = activation, .slope = n.alpha},
                  n.staging);
  return y;
}

template <typename T>
BasicVar<T> matmul(BasicVar<T> a, BasicVar<T> b) {
  detail::require(a.cols() == b.rows(), "matmul", [&] {
    return fmt::format("shapes {} and {} do not multiply", detail::shape(a), detail::shape(b));
  });
  BasicTape<T>& tape = a.tape();
  const BasicVar<T> y = tape.record(a.rows(), b.cols(), &backward_matmul<T>, {a, b});
  BasicNode<T>& n = tape.mutable_node(y);
  detail::product(MatrixMap<T>(n.value, n.rows, n.cols), a.value(), b.value(), {}, n.staging);
  return y;
}

#define MTHRL_NN_INSTANTIATE(T)                                                              \
  template BasicVar<T> linear(BasicVar<T>, BasicVar<T>, BasicVar<T>, Activation, Scalar<T>); \
  template BasicVar<T> matmul(BasicVar<T>, BasicVar<T>);
MTHRL_NN_INSTANTIATE(float)
MTHRL_NN_INSTANTIATE(double)
#undef MTHRL_NN_INSTANTIATE

}  // namespace mthrl::nn
