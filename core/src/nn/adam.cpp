#include "mthrl/nn/adam.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mthrl/rl/state_io.hpp"
#include "option_checks.hpp"

namespace mthrl::nn {
namespace {

template <typename T>
using Chunk = Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>>;

}  // namespace

bool AdamOptions::is_valid(std::string* error) const {
  std::string problem = detail::lr_and_decay_problem(lr, weight_decay);
  if (!problem.empty()) return detail::no_problem(problem, error);
  if (!(beta1 >= 0 && beta1 < 1)) {
    problem = fmt::format("beta1 must be in [0, 1), got {}", beta1);
  } else if (!(beta2 >= 0 && beta2 < 1)) {
    problem = fmt::format("beta2 must be in [0, 1), got {}", beta2);
  } else if (!(std::isfinite(eps) && eps > 0)) {
    problem = fmt::format("eps must be finite and > 0, got {}", eps);
  }
  return detail::no_problem(problem, error);
}

template <typename T>
BasicAdam<T>::BasicAdam(ParameterList<T> parameters, const AdamOptions& options)
    : BasicOptimizer<T>(std::move(parameters), detail::validated(options, "nn::AdamOptions").lr),
      options_(options) {
  for (const BasicParameter<T>* p : this->parameters()) {
    m_.push_back(MatrixR<T>::Zero(p->value.rows(), p->value.cols()));
    v_.push_back(MatrixR<T>::Zero(p->value.rows(), p->value.cols()));
  }
}

template <typename T>
void BasicAdam<T>::update(std::size_t index, T rate, std::int64_t update) {
  BasicParameter<T>& p = *this->parameters()[index];
  const T beta1 = static_cast<T>(options_.beta1);
  const T beta2 = static_cast<T>(options_.beta2);
  const T decay = static_cast<T>(options_.weight_decay);
  // Bias corrections in double: beta2^t is 1 - O(t * 1e-3) and loses digits in float.
  const auto t = static_cast<double>(update);
  const T step_size = static_cast<T>(rate / (1.0 - std::pow(options_.beta1, t)));
  const T inv_sqrt_correction2 = static_cast<T>(1.0 / std::sqrt(1.0 - std::pow(options_.beta2, t)));
  const T eps = static_cast<T>(options_.eps);
  // AdamW shrinks the weights directly; classic Adam adds the L2 term to the gradient.
  const T l2 = options_.decoupled_weight_decay ? T(0) : decay;
  const T shrink = options_.decoupled_weight_decay ? T(1) - rate * decay : T(1);
  // Chunks small enough for L1, so that the three passes below read memory about once.
  constexpr Eigen::Index kChunk = 512;
  const Eigen::Index size = p.value.size();
  for (Eigen::Index begin = 0; begin < size; begin += kChunk) {
    const Eigen::Index n = std::min(kChunk, size - begin);
    Chunk<T> w(p.value.data() + begin, n);
    Chunk<T> m(m_[index].data() + begin, n);
    Chunk<T> v(v_[index].data() + begin, n);
    const auto g = Chunk<T>(p.grad.data() + begin, n) + l2 * w;
    m = beta1 * m + (T(1) - beta1) * g;
    v = beta2 * v + (T(1) - beta2) * g.square();
    w = shrink * w - step_size * m / (v.sqrt() * inv_sqrt_correction2 + eps);
  }
}

template <typename T>
void BasicAdam<T>::visit_rule_state(rl::StateVisitor& v) {
  for (std::size_t i = 0; i < m_.size(); ++i) {
    v.matrix(fmt::format("m/{}", i), m_[i]);
    v.matrix(fmt::format("v/{}", i), v_[i]);
  }
}

template class BasicAdam<float>;
template class BasicAdam<double>;

}  // namespace mthrl::nn
