# MTHRL-HS, tuned, shaped and refunded (docs/results.md, "Smallest changes to the reward"): the
# shaped MTHRL-HS (mthrl_hs_shaped.yaml) trained with a third training-only term that the paper's
# reward lacks (the shaping section, docs/runner.md; TR stays the paper's score): plus 0.4 per
# m/s^2 of |acceleration| each low-level step, a refund of most of R_c's charge of 0.5 (Eq. 20),
# which prices a speed change of dv at 5 dv, more than a learner with the discount 0.95 earns
# back within its horizon, so that without it the learned low levels hardly brake. Picked on
# validation over the tuning seeds 10 and 11 (configs/sweeps/refund.yaml) among the refunds 0
# (shaping.yaml's track1-viol-40), 0.25 and 0.4.
include: mthrl_hs_shaped.yaml
shaping:
  acceleration_refund: 0.4
