#include "ppo_loss.hpp"

#include "mthrl/nn/ops.hpp"

namespace mthrl::ppo {

nn::Var clipped_surrogate(nn::Var log_prob, nn::Var old_log_prob, nn::Var advantage,
                          float clip_range) {
  const nn::Var ratio = nn::exp(log_prob - old_log_prob);
  const nn::Var clipped = nn::clamp(ratio, 1.0f - clip_range, 1.0f + clip_range);
  return -nn::mean(nn::minimum(ratio * advantage, clipped * advantage));
}

}  // namespace mthrl::ppo
