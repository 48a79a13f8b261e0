#pragma once
// The activation arithmetic shared by linear() (fused after the bias) and activate(). Both
// directions work in place on contiguous buffers of n values.

#include <Eigen/Core>

#include "mthrl/nn/activation.hpp"

namespace mthrl::nn::detail {

template <typename T>
using ArrayMap = Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>>;
template <typename T>
using ConstArrayMap = Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>>;
// A node's buffer viewed as a row-major array of its shape, for elementwise arithmetic.
template <typename T>
using ArrayMapR = Eigen::Map<Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
template <typename T>
using ConstArrayMapR =
    Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

// y = f(y).
template <typename T>
void activate_in_place(T* data, Eigen::Index n, Activation activation, T slope) {
  ArrayMap<T> y(data, n);
  switch (activation) {
    case Activation::kIdentity:
      return;
    case Activation::kRelu:
      y = y.max(T(0));
      return;
    case Activation::kLeakyRelu:
      y = (y > T(0)).select(y, slope * y);
      return;
    case Activation::kTanh:
      y = y.tanh();
      return;
    case Activation::kSigmoid:
      y = y.logistic();
      return;
    case Activation::kSoftplus:
      // max(x, 0) + log(1 + e^-|x|): no overflow for large |x|.
      y = y.max(T(0)) + (-y.abs()).exp().log1p();
      return;
  }
}

// dz = dy * f'(z), from the output y = f(z) alone (which is why linear() keeps no pre-activation).
template <typename T>
void activation_backward(const T* y_data, const T* dy_data, T* dz_data, Eigen::Index n,
                         Activation activation, T slope) {
  ConstArrayMap<T> y(y_data, n);
  ConstArrayMap<T> dy(dy_data, n);
  ArrayMap<T> dz(dz_data, n);
  switch (activation) {
    case Activation::kIdentity:
      dz = dy;
      return;
    case Activation::kRelu:
      dz = (y > T(0)).select(dy, T(0));
      return;
    case Activation::kLeakyRelu:
      dz = (y > T(0)).select(dy, slope * dy);
      return;
    case Activation::kTanh:
      dz = dy * (T(1) - y.square());
      return;
    case Activation::kSigmoid:
      dz = dy * y * (T(1) - y);
      return;
    case Activation::kSoftplus:
      // f'(z) = sigmoid(z) = 1 - e^-y; expm1 keeps it exact for tiny y.
      dz = dy * -((-y).expm1());
      return;
  }
}

}  // namespace mthrl::nn::detail
