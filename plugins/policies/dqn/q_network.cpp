#include "q_network.hpp"

#include <stdexcept>

namespace mthrl::dqn {

namespace {

nn::MlpSpec layers(std::vector<int> widths, nn::Activation hidden, nn::Activation output) {
  nn::MlpSpec spec;
  spec.widths = std::move(widths);
  spec.hidden_activation = hidden;
  spec.output_activation = output;
  return spec;
}

}  // namespace

QNetwork::QNetwork(const QNetworkSpec& spec, rl::Rng& rng) : dueling_(spec.dueling) {
  std::vector<int> widths = {spec.observation_size};
  widths.insert(widths.end(), spec.hidden.begin(), spec.hidden.end());
  if (!dueling_) {
    widths.push_back(spec.options);
    parts_.emplace_back(layers(widths, spec.activation, nn::Activation::kIdentity), rng);
  } else {
    if (spec.hidden.empty()) throw std::invalid_argument("dqn: a dueling head needs hidden layers");
    nn::MlpSpec trunk = layers(widths, spec.activation, spec.activation);
    trunk.output_init = trunk.hidden_init;  // its output is a hidden layer of the whole net
    const int features = spec.hidden.back();
    parts_.emplace_back(trunk, rng);
    parts_.emplace_back(layers({features, 1}, spec.activation, nn::Activation::kIdentity), rng);
    parts_.emplace_back(
        layers({features, spec.options}, spec.activation, nn::Activation::kIdentity), rng);
    // Unique checkpoint names: every part's layers are called layer0, layer1, ...
    const char* names[] = {"trunk.", "value.", "advantage."};
    for (int i = 0; i < 3; ++i) {
      for (nn::Parameter* p : parts_[i].parameters()) p->name = names[i] + p->name;
    }
  }
  list_parameters();
}

QNetwork::QNetwork(const QNetwork& other) : dueling_(other.dueling_), parts_(other.parts_) {
  list_parameters();
}

QNetwork& QNetwork::operator=(const QNetwork& other) {
  dueling_ = other.dueling_;
  parts_ = other.parts_;
  list_parameters();
  return *this;
}

void QNetwork::list_parameters() {
  parameters_.clear();
  for (const nn::Mlp& part : parts_) {
    parameters_.insert(parameters_.end(), part.parameters().begin(), part.parameters().end());
  }
}

nn::Var QNetwork::forward(nn::Var observation) {
  if (!dueling_) return parts_[0].forward(observation);
  const nn::Var features = parts_[0].forward(observation);
  const nn::Var value = parts_[1].forward(features);
  const nn::Var advantage = parts_[2].forward(features);
  const float inv_k = 1.0f / static_cast<float>(advantage.cols());
  return (advantage - nn::row_sum(advantage) * inv_k) + value;
}

}  // namespace mthrl::dqn
