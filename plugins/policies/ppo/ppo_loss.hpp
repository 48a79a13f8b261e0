#pragma once
// The clipped surrogate objective of PPO (Schulman et al. 2017), as a loss to minimise:
//
//   rho = exp(log pi(a|s) - log pi_old(a|s)),   L = -mean(min(rho A, clip(rho, 1 - eps, 1 + eps)
//   A))
//
// Its gradient with respect to log pi is -rho A / B inside the trust region and 0 where the clip
// binds: rho > 1 + eps with A > 0, or rho < 1 - eps with A < 0.

#include "mthrl/nn/tape.hpp"

namespace mthrl::ppo {

// log_prob, old_log_prob and advantage are B x 1 on one tape; returns 1 x 1.
nn::Var clipped_surrogate(nn::Var log_prob, nn::Var old_log_prob, nn::Var advantage,
                          float clip_range);

}  // namespace mthrl::ppo
