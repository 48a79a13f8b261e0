#include "mthrl/nn/mlp.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "mthrl/nn/ops.hpp"

namespace mthrl::nn {
namespace {

bool fail(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return false;
}

bool init_is_valid(const Init& init, const char* field, std::string* error) {
  if (init.kind != InitKind::kZeros && !(std::isfinite(init.gain) && init.gain > 0)) {
    return fail(error, fmt::format("{}.gain must be finite and > 0, got {}", field, init.gain));
  }
  return true;
}

}  // namespace

bool MlpSpec::is_valid(std::string* error) const {
  if (widths.size() < 2) {
    return fail(error, fmt::format("widths needs at least 2 entries (input and output), got {}",
                                   widths.size()));
  }
  for (std::size_t i = 0; i < widths.size(); ++i) {
    if (widths[i] < 1)
      return fail(error, fmt::format("widths[{}] must be >= 1, got {}", i, widths[i]));
  }
  if (!(std::isfinite(leaky_slope) && leaky_slope >= 0)) {
    return fail(error, fmt::format("leaky_slope must be finite and >= 0, got {}", leaky_slope));
  }
  return init_is_valid(hidden_init, "hidden_init", error) &&
         init_is_valid(output_init, "output_init", error);
}

template <typename T>
BasicMlp<T>::BasicMlp(const MlpSpec& spec, rl::Rng& rng) : spec_(spec) {
  std::string error;
  if (!spec.is_valid(&error)) throw std::invalid_argument("nn::MlpSpec: " + error);
  const int layers = static_cast<int>(spec.widths.size()) - 1;
  params_.reserve(2 * layers);
  for (int i = 0; i < layers; ++i) {
    params_.emplace_back(fmt::format("layer{}.weight", i), spec.widths[i], spec.widths[i + 1]);
    const bool last = i + 1 == layers;
    initialize(params_.back().value, last ? spec.output_init : spec.hidden_init, rng);
    params_.emplace_back(fmt::format("layer{}.bias", i), 1, spec.widths[i + 1]);
  }
  list_parameters();
}

template <typename T>
BasicMlp<T>::BasicMlp(const BasicMlp& other) : spec_(other.spec_), params_(other.params_) {
  list_parameters();
}

template <typename T>
BasicMlp<T>& BasicMlp<T>::operator=(const BasicMlp& other) {
  if (this != &other) {
    spec_ = other.spec_;
    params_ = other.params_;
    list_parameters();
  }
  return *this;
}

template <typename T>
void BasicMlp<T>::list_parameters() {
  list_.clear();
  for (BasicParameter<T>& p : params_) list_.push_back(&p);
}

template <typename T>
BasicVar<T> BasicMlp<T>::forward(BasicVar<T> x) {
  BasicTape<T>& tape = x.tape();
  const int layers = num_layers();
  for (int i = 0; i < layers; ++i) {
    const Activation activation =
        i + 1 == layers ? spec_.output_activation : spec_.hidden_activation;
    x = linear(x, tape.param(weight(i)), tape.param(bias(i)), activation,
               static_cast<T>(spec_.leaky_slope));
  }
  return x;
}

template <typename T>
std::int64_t BasicMlp<T>::num_scalars() const {
  std::int64_t total = 0;
  for (const BasicParameter<T>& p : params_) total += p.value.size();
  return total;
}

template <typename T>
void BasicMlp<T>::set_frozen(bool frozen) {
  for (BasicParameter<T>& p : params_) p.frozen = frozen;
}

template <typename T>
bool BasicMlp<T>::frozen() const {
  for (const BasicParameter<T>& p : params_) {
    if (!p.frozen) return false;
  }
  return true;
}

template <typename T>
void BasicMlp<T>::zero_grad() {
  for (BasicParameter<T>& p : params_) p.zero_grad();
}

template class BasicMlp<float>;
template class BasicMlp<double>;

}  // namespace mthrl::nn
