#pragma once
// The Q network of dqn: an MLP from the observation to one value per option, or a dueling one
// (Wang et al. 2016): a shared trunk, a value head V(s) and an advantage head A(s, k), combined as
// Q(s, k) = V(s) + A(s, k) - mean_j A(s, j). Copying it makes a target network.

#include <vector>

#include "mthrl/nn/nn.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::dqn {

struct QNetworkSpec {
  int observation_size = 0;
  int options = 0;
  std::vector<int> hidden = {256, 256};
  nn::Activation activation = nn::Activation::kRelu;
  bool dueling = false;  // needs at least one hidden layer
};

class QNetwork {
 public:
  // Throws std::invalid_argument for an unbuildable spec.
  QNetwork(const QNetworkSpec& spec, rl::Rng& rng);
  QNetwork(const QNetwork& other);
  QNetwork& operator=(const QNetwork& other);

  // B x observation_size -> B x options.
  nn::Var forward(nn::Var observation);

  const nn::ParameterList<float>& parameters() const { return parameters_; }
  // The parts in order: the MLP (plain), or trunk, value head, advantage head (dueling).
  std::vector<nn::Mlp>& parts() { return parts_; }

 private:
  void list_parameters();

  bool dueling_;
  std::vector<nn::Mlp> parts_;
  nn::ParameterList<float> parameters_;
};

}  // namespace mthrl::dqn
