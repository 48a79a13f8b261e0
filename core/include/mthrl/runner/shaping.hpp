#pragma once
// The `shaping:` section of an experiment config: training-only reward terms that the paper does
// not have, for measuring the smallest change to its reward (docs/results.md). They are added to
// R^l (Eq. 20) where a method trains, like the K terms of R_s, and never to the scoring reward,
// so TR stays the paper's score (TR_train shows the difference). The section is optional: a
// config without it trains on the paper's reward, and its resolved config (and so a sweep run's
// identity) has no shaping section at all.
//
//   shaping:
//     guidance_tracking: 0.2   # minus this per metre of lateral distance to the guidance path
//     violation: -40           # added at a violation, on top of the env's f_v weight (-10)
//     acceleration_refund: 0.4 # plus this per m/s^2 of |acceleration|: R_c charges 0.5
//     acceleration_refund_fade: 4000  # the refund falls linearly to 0 over these episodes
#include <cstdint>
#include <string>
#include <vector>

#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/settings.hpp"
#include "mthrl/export.hpp"

namespace mthrl {
struct MotionGuidance;  // guidance.hpp; declared only, so that runner_options.hpp stays light
}  // namespace mthrl

namespace mthrl::runner {

struct Shaping {
  // Weight of -|lateral distance to the guidance path| [1/m] per low-level step: the term that
  // pays a low level for following the motion guidance it is given (R^l has none).
  double guidance_tracking = 0;
  // Added to R^l at a step with a violation (f_v = 1: a collision or leaving the road), on top of
  // the env's own weight of f_v: a learner with a short horizon finds braking dearer than a
  // collision at -10 (docs/results.md). r_h of such a segment stays runner.r_vio.
  double violation = 0;
  // Plus this per m/s^2 of |acceleration| per low-level step [1/(m/s^2)]: a refund of part of
  // R_c's acceleration charge (0.5 in Eq. 20, which prices a speed change of dv at 5 dv, beyond
  // what a learner with the discount 0.95 earns back within its horizon: docs/results.md).
  // Below R_c's weight the net charge stays a charge, so changing speed never pays by itself.
  double acceleration_refund = 0;
  // Training episodes over which the refund falls linearly to 0: training episode k (from 1)
  // earns acceleration_refund x max(0, 1 - k / acceleration_refund_fade). 0: it never falls.
  // A refund that teaches braking early need not keep paying for it once the policy brakes.
  std::int64_t acceleration_refund_fade = 0;

  bool any() const { return guidance_tracking != 0 || violation != 0 || acceleration_refund != 0; }
};

// The declared keys of the shaping section.
MTHRL_API std::vector<KeySpec> shaping_keys();

// The terms from a validated shaping section.
MTHRL_API Shaping read_shaping(const Settings& settings);

// How far the ego is from its guidance's path, sideways [m]: the lateral coordinate of the first
// path point ahead (an updated guidance holds no passed point, guidance.hpp), or of the target
// when no point is left. The points' frame is the ego's, so this is the ego's offset from the path
// a few metres ahead.
MTHRL_API double lateral_tracking_error(const MotionGuidance& guidance);

// What one low-level step did, as the shaping terms see it.
struct ShapedStep {
  const MotionGuidance* guidance = nullptr;  // null: a method without one
  bool violation = false;
  double acceleration = 0;  // the executed action's [m/s^2]
  // Training episodes begun, this one included (an evaluation episode: those before it).
  std::int64_t training_episode = 0;
};

// The refund per m/s^2 in training episode `training_episode` (from 1): acceleration_refund,
// faded by acceleration_refund_fade.
MTHRL_API double acceleration_refund_in(const Shaping& shaping, std::int64_t training_episode);

// The shaping terms of one low-level step: -guidance_tracking x lateral_tracking_error(*guidance)
// where there is a guidance, plus `violation` where the step violated, plus
// acceleration_refund_in(shaping, training_episode) x |acceleration|.
MTHRL_API double shaping_reward(const Shaping& shaping, const ShapedStep& step);

}  // namespace mthrl::runner
