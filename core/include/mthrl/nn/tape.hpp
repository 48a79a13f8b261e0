#pragma once
// The tape: reverse-mode automatic differentiation over batched row-major matrices.
//
// A Tape records the values computed by the ops of ops.hpp, one node per op, and backward()
// walks the nodes in reverse to accumulate gradients. A Var is a small handle (tape, node id)
// to one recorded value:
//
//   nn::Tape tape;
//   nn::Var x = tape.input(states);                    // 256x42, a constant
//   nn::Var q = critic.forward(concat_cols(x, actor.forward(x)));
//   nn::Var loss = -mean(q);
//   tape.backward(loss);                               // fills Parameter::grad
//   ...
//   tape.clear();                                      // next step: same tape, same buffers
//
// Steady state without allocation: clear() forgets the nodes but keeps their buffers, so a tape
// that records the same sequence of ops with the same shapes every step reuses its memory and
// never allocates after the first step. Keep one tape per kind of update (critic update, actor
// update, acting) so that each sees the same sequence every time.
//
// Which gradients are computed: a node needs a gradient when one of its inputs does; the leaves
// that do are tape.variable() and tape.param() of a parameter that is not frozen. backward()
// skips every node that does not need one, so a frozen critic costs its input gradients (the
// path to the actor) and nothing else, and the first layer of a net fed by tape.input() never
// computes the gradient of its input.
//
// Errors: shape mismatches throw std::invalid_argument naming the op and the shapes; using a
// Var after clear() or on another tape throws std::logic_error.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/nn/parameter.hpp"

namespace mthrl::nn {

template <typename T>
class BasicTape;

// A value recorded on a tape. Cheap to copy; valid until the tape is cleared.
template <typename T>
class BasicVar {
 public:
  BasicVar() = default;

  // Throws std::logic_error for a default-constructed Var.
  BasicTape<T>& tape() const;
  int id() const { return id_; }
  int rows() const;
  int cols() const;
  ConstMatrixMap<T> value() const;
  // The gradient of the last backward() with respect to this value (see BasicTape::grad).
  ConstMatrixMap<T> grad() const;

 private:
  friend class BasicTape<T>;
  BasicVar(BasicTape<T>* tape, int id, std::uint32_t generation)
      : tape_(tape), id_(id), generation_(generation) {}

  BasicTape<T>* tape_ = nullptr;
  int id_ = -1;
  std::uint32_t generation_ = 0;
};

// One recorded value and what backward() needs to propagate through it. Op implementations fill
// it; users never need to.
template <typename T>
struct BasicNode {
  // Adds this node's gradient, propagated through the op, to the gradients of its inputs.
  using Backward = void (*)(BasicTape<T>& tape, BasicNode& node);

  Backward backward = nullptr;  // null for leaves
  std::array<int, 3> inputs = {-1, -1, -1};
  int rows = 0;
  int cols = 0;
  T* value = nullptr;  // value_storage, a parameter's value, or another node's value
  T* grad = nullptr;   // grad_storage or a parameter's grad; null when !needs_grad
  bool needs_grad = false;
  bool grad_ready = false;        // grad holds contributions of the current backward pass
  bool accumulates = false;       // a parameter's grad: always added to, never overwritten
  bool grad_overwritten = false;  // backward reused grad as working memory (fused linear)
  int option = 0;                 // op-specific (activation kind, column offset, ...)
  T alpha = 0;                    // op-specific constants (slope, bounds, delta, ...)
  T beta = 0;
  MatrixR<T> value_storage;
  MatrixR<T> grad_storage;
  MatrixR<T> scratch;  // op-specific working memory, kept across clear()
  MatrixR<T> staging;  // more of it
  Indices index;       // op-specific indices (gather, row max/min)

  ConstMatrixMap<T> value_map() const { return {value, rows, cols}; }
  ConstMatrixMap<T> grad_map() const { return {grad, rows, cols}; }
};

template <typename T>
class MTHRL_API BasicTape {
 public:
  using Var = BasicVar<T>;
  using Node = BasicNode<T>;

  BasicTape() = default;
  BasicTape(const BasicTape&) = delete;  // Vars point at their tape
  BasicTape& operator=(const BasicTape&) = delete;

  // A constant (observations, targets, masks). The value is copied.
  Var input(ConstMatrixRef<T> value);
  // Like input(), but backward() computes its gradient, readable with grad().
  Var variable(ConstMatrixRef<T> value);
  // The parameter's current value, without a copy. Unless the parameter is frozen, backward()
  // adds the gradient into parameter.grad. The parameter must outlive the tape's use of it and
  // must not change between forward and backward (step the optimiser after backward).
  Var param(BasicParameter<T>& parameter);

  // Back-propagates from a 1x1 loss (seed 1).
  void backward(Var loss);
  // Back-propagates from any value with a given seed gradient of its shape, e.g. the modified
  // dQ/da of "inverting gradients" fed back into the actor.
  void backward(Var output, ConstMatrixRef<T> seed);

  // Forgets every node (all Vars become invalid) but keeps the buffers for the next step.
  void clear();
  int size() const { return size_; }

  ConstMatrixMap<T> value(Var v) const;
  // d(output of the last backward)/d(v). Throws std::logic_error when v needs no gradient, the
  // last backward did not reach it, or v is the output of a linear() with a fused activation,
  // whose backward turns that gradient into the pre-activation one in place (use
  // activate(linear(...)) to keep it).
  ConstMatrixMap<T> grad(Var v) const;

  // ---- For op implementations ----

  // Records a node with an output buffer of the given shape; it needs a gradient when an input
  // does. The op then writes node(result).value.
  Var record(int rows, int cols, typename Node::Backward backward,
             std::initializer_list<Var> inputs);
  // Records a node whose value is the value of `source` reinterpreted as rows x cols, without a
  // copy. With backward == nullptr it is a gradient barrier.
  Var record_view(Var source, int rows, int cols, typename Node::Backward backward);

  // The node of a Var; checks that it belongs to this tape and is still valid.
  const Node& node(Var v) const;
  Node& mutable_node(Var v);
  // Unchecked access by id, for backward functions.
  const Node& node(int id) const { return nodes_[id]; }

  // The gradient buffer of node `id`, ready to be added to: zeroed if this backward pass has not
  // written it yet. Only call for nodes with needs_grad.
  MatrixMap<T> grad_to_add(int id);
  // The gradient buffer of node `id` for an op that can either assign or add: `fresh` says this
  // backward pass has not written it yet, so the op must assign (the buffer holds stale values).
  // Either way the buffer counts as written afterwards. Saves the zeroing pass of grad_to_add.
  struct GradTarget {
    MatrixMap<T> map;
    bool fresh;
  };
  GradTarget grad_target(int id);
  // grad(id) += expression, or = on its first contribution of the pass (no zeroing pass). Does
  // nothing when node `id` needs no gradient.
  template <typename Expr>
  void add_to_grad(int id, const Expr& expression) {
    Node& n = nodes_[id];
    if (!n.needs_grad) return;
    MatrixMap<T> g(n.grad, n.rows, n.cols);
    if (n.grad_ready) {
      g.noalias() += expression;
    } else {
      g.noalias() = expression;
      n.grad_ready = true;
    }
  }

 private:
  // A node slot with its buffers from earlier steps, metadata reset.
  Node& push(int rows, int cols);
  Var leaf(ConstMatrixRef<T> value, bool needs_grad);
  // Gives the newest node its gradient buffer if it needs one and returns its Var.
  Var finish(Node& node, bool needs_grad);
  void check(Var v) const;

  std::vector<Node> nodes_;  // nodes_[size_..] are kept for their buffers
  int size_ = 0;
  std::uint32_t generation_ = 1;
};

template <typename T>
BasicTape<T>& BasicVar<T>::tape() const {
  if (tape_ == nullptr) throw std::logic_error("nn: use of a default-constructed Var");
  return *tape_;
}
template <typename T>
int BasicVar<T>::rows() const {
  return tape().node(*this).rows;
}
template <typename T>
int BasicVar<T>::cols() const {
  return tape().node(*this).cols;
}
template <typename T>
ConstMatrixMap<T> BasicVar<T>::value() const {
  return tape().value(*this);
}
template <typename T>
ConstMatrixMap<T> BasicVar<T>::grad() const {
  return tape().grad(*this);
}

extern template class BasicTape<float>;
extern template class BasicTape<double>;

using Tape = BasicTape<float>;
using Var = BasicVar<float>;

}  // namespace mthrl::nn
