#pragma once
// A multilayer perceptron: linear layers with a fused activation, a different one (or none) after
// the last layer.
//
//   nn::MlpSpec spec{.widths = {42, 256, 128, 2}, .output_activation = nn::Activation::kTanh};
//   rl::Rng rng(rl::derive_seed(seed, "init"));
//   nn::Mlp actor(spec, rng);                 // throws std::invalid_argument on a bad spec
//   nn::Mlp actor_target = actor;             // a deep copy: a target network
//   nn::Var a = actor.forward(tape.input(states));
//
// Parameters are named "layer<i>.weight" (fan_in x fan_out) and "layer<i>.bias" (1 x fan_out),
// layer 0 first; parameters() lists them in that order (weight, bias, weight, bias, ...).

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "mthrl/export.hpp"
#include "mthrl/nn/activation.hpp"
#include "mthrl/nn/init.hpp"
#include "mthrl/nn/parameter.hpp"
#include "mthrl/nn/tape.hpp"

namespace mthrl::nn {

struct MlpSpec {
  std::vector<int> widths;  // input size, hidden widths..., output size: at least two entries
  Activation hidden_activation = Activation::kRelu;
  Activation output_activation = Activation::kIdentity;
  double leaky_slope = kDefaultLeakySlope;  // for kLeakyRelu
  Init hidden_init = {InitKind::kOrthogonal, std::numbers::sqrt2};
  Init output_init = {InitKind::kOrthogonal, 1.0};
  // Biases start at zero.

  // True when the spec can build a net; otherwise false, and *error (if given) names the field,
  // its value and the limit, e.g. "widths[2] must be >= 1, got 0".
  MTHRL_API bool is_valid(std::string* error) const;
};

template <typename T>
class MTHRL_API BasicMlp {
 public:
  BasicMlp(const MlpSpec& spec, rl::Rng& rng);
  BasicMlp(const BasicMlp& other);
  BasicMlp& operator=(const BasicMlp& other);
  BasicMlp(BasicMlp&&) noexcept = default;
  BasicMlp& operator=(BasicMlp&&) noexcept = default;

  // x is B x input_size() on some tape; returns B x output_size() on the same tape.
  BasicVar<T> forward(BasicVar<T> x);

  const ParameterList<T>& parameters() const { return list_; }
  BasicParameter<T>& weight(int layer) { return params_.at(2 * layer); }
  BasicParameter<T>& bias(int layer) { return params_.at(2 * layer + 1); }
  const BasicParameter<T>& weight(int layer) const { return params_.at(2 * layer); }
  const BasicParameter<T>& bias(int layer) const { return params_.at(2 * layer + 1); }

  int num_layers() const { return static_cast<int>(params_.size() / 2); }
  int input_size() const { return spec_.widths.front(); }
  int output_size() const { return spec_.widths.back(); }
  std::int64_t num_scalars() const;  // total number of trainable numbers
  const MlpSpec& spec() const { return spec_; }

  // Freezes or unfreezes every parameter (see parameter.hpp for what frozen means).
  void set_frozen(bool frozen);
  bool frozen() const;  // true when every parameter is frozen
  void zero_grad();

 private:
  void list_parameters();

  MlpSpec spec_;
  std::vector<BasicParameter<T>> params_;
  ParameterList<T> list_;  // points into params_
};

// Freezes a net for the lifetime of the scope and then restores its previous state:
//
//   { nn::FrozenScope frozen(critic); actor_loss = -mean(critic.forward(...)); tape.backward(...);
//   }
template <typename T>
class BasicFrozenScope {
 public:
  explicit BasicFrozenScope(BasicMlp<T>& net) : net_(net), was_frozen_(net.frozen()) {
    net_.set_frozen(true);
  }
  ~BasicFrozenScope() { net_.set_frozen(was_frozen_); }
  BasicFrozenScope(const BasicFrozenScope&) = delete;
  BasicFrozenScope& operator=(const BasicFrozenScope&) = delete;

 private:
  BasicMlp<T>& net_;
  bool was_frozen_;
};

extern template class BasicMlp<float>;
extern template class BasicMlp<double>;

using Mlp = BasicMlp<float>;
using FrozenScope = BasicFrozenScope<float>;

}  // namespace mthrl::nn
