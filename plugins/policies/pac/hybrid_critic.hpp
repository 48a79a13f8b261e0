#pragma once
// Q(s, k, x) for all K options from a critic network that takes [s, x] and outputs K values.
//
//   P-DQN (Xiong et al. 2018): one pass, Q(s, ., x) = net([s, x]) with ALL parameters as input,
//     so Q_k depends on the parameters x_j of other options too.
//   MP-DQN (Bester et al. 2019): K passes; pass k sees [s, 0..0, x_k, 0..0] and Q_k is output k
//     of pass k, so dQ_k/dx_j = 0 for j != k.

#include <map>
#include <utility>

#include "mthrl/nn/nn.hpp"
#include "parameter_space.hpp"

namespace mthrl::pac {

class HybridCritic {
 public:
  HybridCritic(const ParameterSpace& space, bool multi_pass);

  // s B x obs, x B x P (normalised parameters) on one tape -> B x K.
  nn::Var q_values(nn::Mlp& critic, nn::Var s, nn::Var x);
  bool multi_pass() const { return multi_pass_; }

 private:
  struct Masks {
    nn::Matrix block;     // BK x P: row i K + k keeps option k's parameter block
    nn::Matrix diagonal;  // BK x K: row i K + k keeps column k
  };
  const Masks& masks(int batch);

  ParameterSpace space_;
  bool multi_pass_;
  std::map<int, Masks> masks_;  // by batch size: acting (1) and training (B) alternate
};

}  // namespace mthrl::pac
