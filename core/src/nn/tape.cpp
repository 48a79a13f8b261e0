#include "mthrl/nn/tape.hpp"

#include <type_traits>

#include "checks.hpp"

namespace mthrl::nn {

// Node values point into their own storage; growing nodes_ must move that storage, not copy it.
static_assert(std::is_nothrow_move_constructible_v<BasicNode<float>>);

template <typename T>
typename BasicTape<T>::Node& BasicTape<T>::push(int rows, int cols) {
  if (size_ == static_cast<int>(nodes_.size())) nodes_.emplace_back();
  Node& n = nodes_[size_++];
  n.backward = nullptr;
  n.inputs = {-1, -1, -1};
  n.rows = rows;
  n.cols = cols;
  n.value = nullptr;
  n.grad = nullptr;
  n.needs_grad = false;
  n.grad_ready = false;
  n.accumulates = false;
  n.grad_overwritten = false;
  n.option = 0;
  n.alpha = 0;
  n.beta = 0;
  return n;
}

template <typename T>
typename BasicTape<T>::Var BasicTape<T>::finish(Node& n, bool needs_grad) {
  n.needs_grad = needs_grad;
  if (needs_grad) {
    n.grad_storage.resize(n.rows, n.cols);  // no allocation when the shape is the last step's
    n.grad = n.grad_storage.data();
  }
  return Var(this, size_ - 1, generation_);
}

template <typename T>
void BasicTape<T>::check(Var v) const {
  if (v.tape_ != this) throw std::logic_error("nn: a Var of another tape was used");
  if (v.generation_ != generation_ || v.id_ < 0 || v.id_ >= size_) {
    throw std::logic_error("nn: a Var was used after its tape was cleared");
  }
}

template <typename T>
const typename BasicTape<T>::Node& BasicTape<T>::node(Var v) const {
  check(v);
  return nodes_[v.id_];
}

template <typename T>
typename BasicTape<T>::Node& BasicTape<T>::mutable_node(Var v) {
  check(v);
  return nodes_[v.id_];
}

template <typename T>
typename BasicTape<T>::Var BasicTape<T>::leaf(ConstMatrixRef<T> value, bool needs_grad) {
  Node& n = push(static_cast<int>(value.rows()), static_cast<int>(value.cols()));
  n.value_storage = value;  // no allocation when the shape is the last step's
  n.value = n.value_storage.data();
  return finish(n, needs_grad);
}

template <typename T>
typename BasicTape<T>::Var BasicTape<T>::input(ConstMatrixRef<T> value) {
  return leaf(value, false);
}

template <typename T>
typename BasicTape<T>::Var BasicTape<T>::variable(ConstMatrixRef<T> value) {
  return leaf(value, true);
}

template <typename T>
typename BasicTape<T>::Var BasicTape<T>::param(BasicParameter<T>& parameter) {
  Node& n =
      push(static_cast<int>(parameter.value.rows()), static_cast<int>(parameter.value.cols()));
  n.value = parameter.value.data();
  if (!parameter.frozen) {
    n.needs_grad = true;
    n.accumulates = true;
    n.grad = parameter.grad.data();
  }
  return Var(this, size_ - 1, generation_);
}

template <typename T>
typename BasicTape<T>::Var BasicTape<T>::record(int rows, int cols,
                                                typename Node::Backward backward,
                                                std::initializer_list<Var> inputs) {
  bool needs_grad = false;
  for (Var in : inputs) needs_grad = needs_grad || node(in).needs_grad;
  Node& n = push(rows, cols);
  n.backward = backward;
  int slot = 0;
  for (Var in : inputs) n.inputs[slot++] = in.id_;
  n.value_storage.resize(rows, cols);
  n.value = n.value_storage.data();
  return finish(n, needs_grad);
}

template <typename T>
typename BasicTape<T>::Var BasicTape<T>::record_view(Var source, int rows, int cols,
                                                     typename Node::Backward backward) {
  const Node& src = node(source);
  detail::require(static_cast<long>(rows) * cols == static_cast<long>(src.rows) * src.cols, "view",
                  [&] {
                    return fmt::format("cannot view {} as {}", detail::shape(src.rows, src.cols),
                                       detail::shape(rows, cols));
                  });
  T* value = src.value;
  const bool needs_grad = backward != nullptr && src.needs_grad;
  Node& n = push(rows, cols);
  n.backward = backward;
  n.inputs[0] = source.id_;
  n.value = value;
  return finish(n, needs_grad);
}

template <typename T>
void BasicTape<T>::backward(Var loss) {
  const Node& n = node(loss);
  detail::require(n.rows == 1 && n.cols == 1, "backward", [&] {
    return fmt::format("the loss must be 1x1, got {} (pass a seed gradient)",
                       detail::shape(n.rows, n.cols));
  });
  const T one = 1;
  backward(loss, ConstMatrixMap<T>(&one, 1, 1));
}

template <typename T>
void BasicTape<T>::backward(Var output, ConstMatrixRef<T> seed) {
  const Node& out = node(output);
  detail::require(seed.rows() == out.rows && seed.cols() == out.cols, "backward", [&] {
    return fmt::format("seed is {}, output is {}",
                       detail::shape(static_cast<int>(seed.rows()), static_cast<int>(seed.cols())),
                       detail::shape(out.rows, out.cols));
  });
  if (!out.needs_grad) {
    throw std::logic_error(
        "nn::backward: the output depends on no variable or trainable parameter");
  }
  for (int i = 0; i < size_; ++i) {
    nodes_[i].grad_ready = nodes_[i].accumulates;
    nodes_[i].grad_overwritten = false;
  }
  add_to_grad(output.id_, seed);
  for (int i = output.id_; i >= 0; --i) {
    Node& n = nodes_[i];
    if (n.backward != nullptr && n.needs_grad && n.grad_ready) n.backward(*this, n);
  }
}

template <typename T>
void BasicTape<T>::clear() {
  size_ = 0;
  ++generation_;
}

template <typename T>
ConstMatrixMap<T> BasicTape<T>::value(Var v) const {
  return node(v).value_map();
}

template <typename T>
ConstMatrixMap<T> BasicTape<T>::grad(Var v) const {
  const Node& n = node(v);
  if (!n.needs_grad) throw std::logic_error("nn::grad: this value needs no gradient");
  if (!n.grad_ready) throw std::logic_error("nn::grad: the last backward did not reach this value");
  if (n.grad_overwritten) {
    throw std::logic_error(
        "nn::grad: linear() with a fused activation keeps no output gradient; use "
        "activate(linear(...)) to read it");
  }
  return n.grad_map();
}

template <typename T>
typename BasicTape<T>::GradTarget BasicTape<T>::grad_target(int id) {
  Node& n = nodes_[id];
  const bool fresh = !n.grad_ready;
  n.grad_ready = true;
  return {MatrixMap<T>(n.grad, n.rows, n.cols), fresh};
}

template <typename T>
MatrixMap<T> BasicTape<T>::grad_to_add(int id) {
  GradTarget target = grad_target(id);
  if (target.fresh) target.map.setZero();
  return target.map;
}

template class BasicTape<float>;
template class BasicTape<double>;

}  // namespace mthrl::nn
