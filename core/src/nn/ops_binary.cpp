// Elementwise ops of two operands, the right one broadcast over rows and/or columns.

#include "checks.hpp"
#include "mthrl/nn/ops.hpp"

namespace mthrl::nn {
namespace {

// Where element (i, j) of the left operand finds its right operand: b is RxC, 1xC, Rx1 or 1x1.
struct Broadcast {
  int row_step;  // 0 when b has one row
  int col_step;  // 0 when b has one column
  int b_cols;
  int at(int i, int j) const { return i * row_step * b_cols + j * col_step; }
};

template <typename T>
Broadcast broadcast_of(const BasicNode<T>& b) {
  return {b.rows == 1 ? 0 : 1, b.cols == 1 ? 0 : 1, b.cols};
}

// Each op: its value and its partial derivatives in the left (da) and right (db) operand.
struct AddOp {
  template <typename T>
  static T f(T a, T b) {
    return a + b;
  }
  template <typename T>
  static T da(T, T) {
    return 1;
  }
  template <typename T>
  static T db(T, T) {
    return 1;
  }
};
struct SubOp {
  template <typename T>
  static T f(T a, T b) {
    return a - b;
  }
  template <typename T>
  static T da(T, T) {
    return 1;
  }
  template <typename T>
  static T db(T, T) {
    return -1;
  }
};
struct MulOp {
  template <typename T>
  static T f(T a, T b) {
    return a * b;
  }
  template <typename T>
  static T da(T, T b) {
    return b;
  }
  template <typename T>
  static T db(T a, T) {
    return a;
  }
};
struct DivOp {
  template <typename T>
  static T f(T a, T b) {
    return a / b;
  }
  template <typename T>
  static T da(T, T b) {
    return T(1) / b;
  }
  template <typename T>
  static T db(T a, T b) {
    return -a / (b * b);
  }
};
// Ties send the gradient to the left operand.
struct MinOp {
  template <typename T>
  static T f(T a, T b) {
    return a <= b ? a : b;
  }
  template <typename T>
  static T da(T a, T b) {
    return a <= b ? 1 : 0;
  }
  template <typename T>
  static T db(T a, T b) {
    return a <= b ? 0 : 1;
  }
};
struct MaxOp {
  template <typename T>
  static T f(T a, T b) {
    return a >= b ? a : b;
  }
  template <typename T>
  static T da(T a, T b) {
    return a >= b ? 1 : 0;
  }
  template <typename T>
  static T db(T a, T b) {
    return a >= b ? 0 : 1;
  }
};

template <typename T, typename Op>
void backward_binary(BasicTape<T>& tape, BasicNode<T>& n) {
  const BasicNode<T>& a = tape.node(n.inputs[0]);
  const BasicNode<T>& b = tape.node(n.inputs[1]);
  const Broadcast at = broadcast_of(b);
  const T* g = n.grad;
  if (a.needs_grad) {
    T* ga = tape.grad_to_add(n.inputs[0]).data();
    for (int i = 0; i < n.rows; ++i) {
      for (int j = 0; j < n.cols; ++j) {
        const int k = i * n.cols + j;
        ga[k] += g[k] * Op::da(a.value[k], b.value[at.at(i, j)]);
      }
    }
  }
  if (b.needs_grad) {
    T* gb = tape.grad_to_add(n.inputs[1]).data();
    for (int i = 0; i < n.rows; ++i) {
      for (int j = 0; j < n.cols; ++j) {
        const int k = i * n.cols + j;
        gb[at.at(i, j)] += g[k] * Op::db(a.value[k], b.value[at.at(i, j)]);
      }
    }
  }
}

template <typename T, typename Op>
BasicVar<T> binary(BasicVar<T> a, BasicVar<T> b, const char* name) {
  const bool rows_fit = b.rows() == a.rows() || b.rows() == 1;
  const bool cols_fit = b.cols() == a.cols() || b.cols() == 1;
  detail::require(rows_fit && cols_fit, name, [&] {
    return fmt::format(
        "right operand {} does not broadcast to {} (it may be RxC, 1xC, "
        "Rx1 or 1x1)",
        detail::shape(b), detail::shape(a));
  });
  BasicTape<T>& tape = a.tape();
  const BasicVar<T> y = tape.record(a.rows(), a.cols(), &backward_binary<T, Op>, {a, b});
  const BasicNode<T>& n = tape.node(y);
  const BasicNode<T>& an = tape.node(a);
  const BasicNode<T>& bn = tape.node(b);
  const Broadcast at = broadcast_of(bn);
  for (int i = 0; i < n.rows; ++i) {
    for (int j = 0; j < n.cols; ++j) {
      const int k = i * n.cols + j;
      n.value[k] = Op::f(an.value[k], bn.value[at.at(i, j)]);
    }
  }
  return y;
}

}  // namespace

template <typename T>
BasicVar<T> add(BasicVar<T> a, BasicVar<T> b) {
  return binary<T, AddOp>(a, b, "add");
}
template <typename T>
BasicVar<T> sub(BasicVar<T> a, BasicVar<T> b) {
  return binary<T, SubOp>(a, b, "sub");
}
template <typename T>
BasicVar<T> mul(BasicVar<T> a, BasicVar<T> b) {
  return binary<T, MulOp>(a, b, "mul");
}
template <typename T>
BasicVar<T> div(BasicVar<T> a, BasicVar<T> b) {
  return binary<T, DivOp>(a, b, "div");
}
template <typename T>
BasicVar<T> minimum(BasicVar<T> a, BasicVar<T> b) {
  return binary<T, MinOp>(a, b, "minimum");
}
template <typename T>
BasicVar<T> maximum(BasicVar<T> a, BasicVar<T> b) {
  return binary<T, MaxOp>(a, b, "maximum");
}

#define MTHRL_NN_INSTANTIATE(T)                           \
  template BasicVar<T> add(BasicVar<T>, BasicVar<T>);     \
  template BasicVar<T> sub(BasicVar<T>, BasicVar<T>);     \
  template BasicVar<T> mul(BasicVar<T>, BasicVar<T>);     \
  template BasicVar<T> div(BasicVar<T>, BasicVar<T>);     \
  template BasicVar<T> minimum(BasicVar<T>, BasicVar<T>); \
  template BasicVar<T> maximum(BasicVar<T>, BasicVar<T>);
MTHRL_NN_INSTANTIATE(float)
MTHRL_NN_INSTANTIATE(double)
#undef MTHRL_NN_INSTANTIATE

}  // namespace mthrl::nn
