// Picking one column per row (gather, row max/min) and reductions (sum, mean, row sum).

#include "checks.hpp"
#include "mthrl/nn/ops.hpp"

namespace mthrl::nn {
namespace {

// Shared by gather, row_max and row_min: output row i is x(i, node.index(i)).
template <typename T>
void backward_pick(BasicTape<T>& tape, BasicNode<T>& n) {
  MatrixMap<T> gx = tape.grad_to_add(n.inputs[0]);
  for (int i = 0; i < n.rows; ++i) gx(i, n.index[i]) += n.grad[i];
}

template <typename T>
BasicVar<T> record_pick(BasicVar<T> x) {
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y = tape.record(x.rows(), 1, &backward_pick<T>, {x});
  tape.mutable_node(y).index.resize(x.rows());
  return y;
}

// Picks the first extreme column of each row: better(a, b) says a beats b.
template <typename T, typename Better>
BasicVar<T> row_extreme(BasicVar<T> x, Better better) {
  const BasicVar<T> y = record_pick(x);
  BasicNode<T>& n = x.tape().mutable_node(y);
  const ConstMatrixMap<T> in = x.value();
  for (int i = 0; i < in.rows(); ++i) {
    int best = 0;
    for (int j = 1; j < in.cols(); ++j) {
      if (better(in(i, j), in(i, best))) best = j;
    }
    n.index[i] = best;
    n.value[i] = in(i, best);
  }
  return y;
}

template <typename T>
void backward_sum(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& x = tape.node(n.inputs[0]);
  // alpha is 1 for sum and 1/size for mean.
  tape.add_to_grad(n.inputs[0], MatrixR<T>::Constant(x.rows, x.cols, n.alpha * n.grad[0]));
}

template <typename T>
BasicVar<T> record_total(BasicVar<T> x, T scale) {
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y = tape.record(1, 1, &backward_sum<T>, {x});
  BasicNode<T>& n = tape.mutable_node(y);
  n.alpha = scale;
  n.value[0] = scale * x.value().sum();
  return y;
}

template <typename T>
void backward_row_sum(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& x = tape.node(n.inputs[0]);
  tape.add_to_grad(n.inputs[0], n.grad_map().replicate(1, x.cols));
}

}  // namespace

template <typename T>
BasicVar<T> gather(BasicVar<T> x, const Indices& index) {
  detail::require(index.size() == x.rows(), "gather",
                  [&] { return fmt::format("{} indices for {} rows", index.size(), x.rows()); });
  for (Eigen::Index i = 0; i < index.size(); ++i) {
    detail::require(index[i] >= 0 && index[i] < x.cols(), "gather", [&] {
      return fmt::format("index {} of row {} is outside [0, {})", index[i], i, x.cols());
    });
  }
  const BasicVar<T> y = record_pick(x);
  BasicNode<T>& n = x.tape().mutable_node(y);
  const ConstMatrixMap<T> in = x.value();
  n.index = index;
  for (int i = 0; i < n.rows; ++i) n.value[i] = in(i, index[i]);
  return y;
}

template <typename T>
BasicVar<T> row_max(BasicVar<T> x) {
  return row_extreme(x, [](T a, T b) { return a > b; });
}

template <typename T>
BasicVar<T> row_min(BasicVar<T> x) {
  return row_extreme(x, [](T a, T b) { return a < b; });
}

template <typename T>
BasicVar<T> sum(BasicVar<T> x) {
  return record_total(x, T(1));
}

template <typename T>
BasicVar<T> mean(BasicVar<T> x) {
  return record_total(x, T(1) / static_cast<T>(x.rows() * x.cols()));
}

template <typename T>
BasicVar<T> row_sum(BasicVar<T> x) {
  BasicTape<T>& tape = x.tape();
  const BasicVar<T> y = tape.record(x.rows(), 1, &backward_row_sum<T>, {x});
  MatrixMap<T>(tape.mutable_node(y).value, x.rows(), 1) = x.value().rowwise().sum();
  return y;
}

template <typename T>
void row_argmax(ConstMatrixRef<T> x, Indices& out) {
  out.resize(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) x.row(i).maxCoeff(&out[i]);
}

#define MTHRL_NN_INSTANTIATE(T)                             \
  template BasicVar<T> gather(BasicVar<T>, const Indices&); \
  template BasicVar<T> row_max(BasicVar<T>);                \
  template BasicVar<T> row_min(BasicVar<T>);                \
  template BasicVar<T> sum(BasicVar<T>);                    \
  template BasicVar<T> mean(BasicVar<T>);                   \
  template BasicVar<T> row_sum(BasicVar<T>);                \
  template void row_argmax(ConstMatrixRef<T>, Indices&);
MTHRL_NN_INSTANTIATE(float)
MTHRL_NN_INSTANTIATE(double)
#undef MTHRL_NN_INSTANTIATE

}  // namespace mthrl::nn
