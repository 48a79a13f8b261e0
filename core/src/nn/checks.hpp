#pragma once
// Argument checks shared by the ops: one-line messages that name the op and the shapes.

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace mthrl::nn::detail {

inline std::string shape(int rows, int cols) { return fmt::format("{}x{}", rows, cols); }

template <typename VarT>
std::string shape(VarT v) {
  return shape(v.rows(), v.cols());
}

// Throws std::invalid_argument("nn::<op>: <what>") unless `ok`.
inline void require(bool ok, const char* op, const std::string& what) {
  if (!ok) throw std::invalid_argument(fmt::format("nn::{}: {}", op, what));
}

template <typename VarT>
void require_same_shape(VarT a, VarT b, const char* op) {
  require(a.rows() == b.rows() && a.cols() == b.cols(), op,
          fmt::format("shapes {} and {} differ", shape(a), shape(b)));
}

}  // namespace mthrl::nn::detail
