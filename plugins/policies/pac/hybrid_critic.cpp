#include "hybrid_critic.hpp"

namespace mthrl::pac {

HybridCritic::HybridCritic(const ParameterSpace& space, bool multi_pass)
    : space_(space), multi_pass_(multi_pass) {}

const HybridCritic::Masks& HybridCritic::masks(int batch) {
  auto [it, inserted] = masks_.try_emplace(batch);
  if (!inserted) return it->second;
  const int k_count = space_.options();
  Masks& m = it->second;
  m.block = nn::Matrix::Zero(batch * k_count, space_.size());
  m.diagonal = nn::Matrix::Zero(batch * k_count, k_count);
  for (int i = 0; i < batch; ++i) {
    for (int k = 0; k < k_count; ++k) {
      const int row = i * k_count + k;
      m.block.row(row).segment(space_.offset(k), space_.size(k)).setOnes();
      m.diagonal(row, k) = 1;
    }
  }
  return m;
}

nn::Var HybridCritic::q_values(nn::Mlp& critic, nn::Var s, nn::Var x) {
  if (!multi_pass_) return critic.forward(nn::concat_cols(s, x));
  nn::Tape& tape = s.tape();
  const int batch = s.rows(), k_count = space_.options();
  const Masks& m = masks(batch);
  const nn::Var own_block = nn::repeat_rows(x, k_count) * tape.input(m.block);
  const nn::Var all = critic.forward(nn::concat_cols(nn::repeat_rows(s, k_count), own_block));
  return nn::reshape(nn::row_sum(all * tape.input(m.diagonal)), batch, k_count);
}

}  // namespace mthrl::pac
