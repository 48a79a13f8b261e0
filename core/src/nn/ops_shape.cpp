// Ops that move values around: concatenation, slicing, row repetition, views.

#include "checks.hpp"
#include "mthrl/nn/ops.hpp"

namespace mthrl::nn {
namespace {

template <typename T>
void backward_concat_cols(BasicTape<T>& tape, BasicNode<T>& n) {
  const ConstMatrixMap<T> g = n.grad_map();
  const int left_cols = tape.node(n.inputs[0]).cols;
  tape.add_to_grad(n.inputs[0], g.leftCols(left_cols));
  tape.add_to_grad(n.inputs[1], g.rightCols(n.cols - left_cols));
}

template <typename T>
void backward_slice_cols(BasicTape<T>& tape, BasicNode<T>& n) {
  tape.grad_to_add(n.inputs[0]).middleCols(n.option, n.cols) += n.grad_map();
}

template <typename T>
void backward_repeat_rows(BasicTape<T>& tape, BasicNode<T>& n) {
  MatrixMap<T> gx = tape.grad_to_add(n.inputs[0]);
  const ConstMatrixMap<T> g = n.grad_map();
  const int times = n.option;
  for (int i = 0; i < gx.rows(); ++i) gx.row(i) += g.middleRows(i * times, times).colwise().sum();
}

template <typename T>
void backward_reshape(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& x = tape.node(n.inputs[0]);
  tape.add_to_grad(n.inputs[0], ConstMatrixMap<T>(n.grad, x.rows, x.cols));
}

}  // namespace

template <typename T>
BasicVar<T> concat_cols(BasicVar<T> a, BasicVar<T> b) {
  detail::require(a.rows() == b.rows(), "concat_cols", [&] {
    return fmt::format("row counts differ: {} and {}", detail::shape(a), detail::shape(b));
  });
  BasicTape<T>& tape = a.tape();
  const BasicVar<T> y =
      tape.record(a.rows(), a.cols() + b.cols(), &backward_concat_cols<T>, {a, b});
  MatrixMap<T> out(tape.mutable_node(y).value, y.rows(), y.cols());
  out.leftCols(a.cols()) = a.value();
  out.rightCols(b.cols()) = b.value();
  return y;
}

template <typename T>
BasicVar<T> slice_cols(BasicVar<T> x, int begin, int count) {
  detail::require(begin >= 0 && count > 0 && begin + count <= x.cols(), "slice_cols", [&] {
    return fmt::format("columns [{}, {}) are not inside {}", begin, begin + count,
                       detail::shape(x));
  });
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y = tape.record(x.rows(), count, &backward_slice_cols<T>, {x});
  BasicNode<T>& n = tape.mutable_node(y);
  n.option = begin;
  MatrixMap<T>(n.value, n.rows, n.cols) = x.value().middleCols(begin, count);
  return y;
}

template <typename T>
BasicVar<T> repeat_rows(BasicVar<T> x, int times) {
  detail::require(times >= 1, "repeat_rows",
                  [&] { return fmt::format("times must be >= 1, got {}", times); });
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y = tape.record(x.rows() * times, x.cols(), &backward_repeat_rows<T>, {x});
  BasicNode<T>& n = tape.mutable_node(y);
  n.option = times;
  MatrixMap<T> out(n.value, n.rows, n.cols);
  const ConstMatrixMap<T> in = x.value();
  for (int i = 0; i < in.rows(); ++i) out.middleRows(i * times, times).rowwise() = in.row(i);
  return y;
}

template <typename T>
BasicVar<T> reshape(BasicVar<T> x, int rows, int cols) {
  return x.tape().record_view(x, rows, cols, &backward_reshape<T>);
}

template <typename T>
BasicVar<T> stop_gradient(BasicVar<T> x) {
  return x.tape().record_view(x, x.rows(), x.cols(), nullptr);
}

#define MTHRL_NN_INSTANTIATE(T)                               \
  template BasicVar<T> concat_cols(BasicVar<T>, BasicVar<T>); \
  template BasicVar<T> slice_cols(BasicVar<T>, int, int);     \
  template BasicVar<T> repeat_rows(BasicVar<T>, int);         \
  template BasicVar<T> reshape(BasicVar<T>, int, int);        \
  template BasicVar<T> stop_gradient(BasicVar<T>);
MTHRL_NN_INSTANTIATE(float)
MTHRL_NN_INSTANTIATE(double)
#undef MTHRL_NN_INSTANTIATE

}  // namespace mthrl::nn
