# The other gap of the paper's reward that docs/results.md names ("The learned low levels do not
# use the acceleration"): R_c (Eq. 20) charges 0.5 per m/s^2 every 0.1 s step, so a speed change
# of dv costs 5 dv whatever its rate, and R_e pays it back only after about 9 s, beyond the about
# 2 s that a learner with the discount 0.95 weighs; so the learned low levels hardly brake. The
# training-only acceleration refund of the shaping section (docs/runner.md) pays part of that
# charge back; TR stays the paper's score. On the shaped MTHRL-HS (mthrl_hs_shaped.yaml), with
# the protocol of shaping.yaml (the tuning seeds 10 and 11, 500 episodes, validated every 50),
# whose track1-viol-40 runs are these runs without the refund:
#   refund0.25  a speed change costs 2.5 dv (pays back after about 4.5 s)
#   refund0.4   a speed change costs 1 dv (after about 1.8 s)
#
#   mthrl sweep configs/sweeps/refund.yaml --out results/refund
set: [runner.episodes=500, runner.eval_every=50]
eval: {episodes: 20, seed_base: 1000000}
configs: [../mthrl_hs_shaped.yaml]
seeds: [10, 11]
variants:
  refund0.25: [shaping.acceleration_refund=0.25]
  refund0.4: [shaping.acceleration_refund=0.4]
