#include "mthrl/nn/target_update.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mthrl::nn {
namespace {

template <typename T>
void require_matching(const ParameterList<T>& target, const ParameterList<T>& source,
                      const char* op) {
  if (target.size() != source.size()) {
    throw std::invalid_argument(fmt::format("nn::{}: {} target parameters, {} source parameters",
                                            op, target.size(), source.size()));
  }
  for (std::size_t i = 0; i < target.size(); ++i) {
    const auto& t = target[i]->value;
    const auto& s = source[i]->value;
    if (t.rows() != s.rows() || t.cols() != s.cols()) {
      throw std::invalid_argument(
          fmt::format("nn::{}: parameter {} ('{}') is {}x{} in the target, "
                      "{}x{} in the source",
                      op, i, target[i]->name, t.rows(), t.cols(), s.rows(), s.cols()));
    }
  }
}

}  // namespace

template <typename T>
void polyak_update(const ParameterList<T>& target, const ParameterList<T>& source, T tau) {
  if (!(tau >= 0 && tau <= 1)) {
    throw std::invalid_argument(
        fmt::format("nn::polyak_update: tau must be in [0, 1], got {}", tau));
  }
  require_matching(target, source, "polyak_update");
  for (std::size_t i = 0; i < target.size(); ++i) {
    target[i]->value = (T(1) - tau) * target[i]->value + tau * source[i]->value;
  }
}

template <typename T>
void hard_update(const ParameterList<T>& target, const ParameterList<T>& source) {
  require_matching(target, source, "hard_update");
  for (std::size_t i = 0; i < target.size(); ++i) target[i]->value = source[i]->value;
}

template void polyak_update(const ParameterList<float>&, const ParameterList<float>&, float);
template void polyak_update(const ParameterList<double>&, const ParameterList<double>&, double);
template void hard_update(const ParameterList<float>&, const ParameterList<float>&);
template void hard_update(const ParameterList<double>&, const ParameterList<double>&);

}  // namespace mthrl::nn
