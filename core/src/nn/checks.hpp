#pragma once
// Argument checks shared by the ops: one-line messages that name the op and the shapes.

#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace mthrl::nn::detail {

inline std::string shape(int rows, int cols) { return fmt::format("{}x{}", rows, cols); }

template <typename VarT>
std::string shape(VarT v) {
  return shape(v.rows(), v.cols());
}

[[noreturn]] inline void fail(const char* op, const std::string& what) {
  throw std::invalid_argument(fmt::format("nn::{}: {}", op, what));
}

// Throws std::invalid_argument("nn::<op>: <what>") unless `ok`. `what` is a string, or a callable
// returning one: ops run on every step, and formatting a message that is not needed costs as
// much as a small layer's forward pass.
template <typename Message>
void require(bool ok, const char* op, Message&& what) {
  if (ok) [[likely]]
    return;
  if constexpr (std::is_invocable_v<Message>) {
    fail(op, what());
  } else {
    fail(op, std::string(what));
  }
}

template <typename VarT>
void require_same_shape(VarT a, VarT b, const char* op) {
  require(a.rows() == b.rows() && a.cols() == b.cols(), op,
          [&] { return fmt::format("shapes {} and {} differ", shape(a), shape(b)); });
}

}  // namespace mthrl::nn::detail
